"""The HTTP contract: request and response models. Physics models are reused, never copied."""
