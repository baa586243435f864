"""One thin router per resource: validate, call the service or the repository, answer."""
