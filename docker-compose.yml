# The whole service on one machine: `docker compose up --build`, then create a key with
# `docker compose run --rm migrate damper keys create --team NAME` and call http://localhost:8000.
#
# api, worker and migrate run the one image built from ./Dockerfile. Every variable in
# x-app.environment is a field of app.core.config.Settings (tests/service/test_containers.py checks).

x-app: &app
  build:
    context: .
    dockerfile: Dockerfile
  image: damper-service:local
  environment:
    DATABASE_URL: postgresql+psycopg://damper:damper@postgres:5432/damper
    REDIS_URL: redis://redis:6379/0
    QUEUE_NAME: damper

x-app-depends-on: &app-depends-on
  migrate:
    condition: service_completed_successfully
  redis:
    condition: service_healthy
  postgres:
    condition: service_healthy

services:
  api:
    <<: *app
    command: ["uvicorn", "app.main:app", "--host", "0.0.0.0", "--port", "8000"]
    ports:
      - "8000:8000"
    depends_on: *app-depends-on
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/v1/health', timeout=4).status == 200 else 1)"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 30s

  worker:
    <<: *app
    command: ["python", "-m", "worker"]
    deploy:
      replicas: 2
    depends_on: *app-depends-on
    restart: unless-stopped
    # SIGTERM: RQ finishes the running task; an idle worker exits in ~2-3 s (its pub/sub thread
    # polls every second). A task cut off by the SIGKILL after this is re-queued by the reaper.
    stop_grace_period: 90s
    healthcheck:
      disable: true  # the image's HEALTHCHECK probes the API port, which a worker does not serve

  migrate:
    <<: *app
    command: ["damper", "db", "upgrade"]
    restart: "no"
    depends_on:
      postgres:
        condition: service_healthy
    healthcheck:
      disable: true

  redis:
    image: redis:7-alpine
    # Redis only dispatches work; every state and result is in PostgreSQL, so no persistence.
    command: ["redis-server", "--save", "", "--appendonly", "no"]
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10

  postgres:
    image: postgres:16-alpine
    environment:
      POSTGRES_USER: damper
      POSTGRES_PASSWORD: damper
      POSTGRES_DB: damper
    volumes:
      - postgres-data:/var/lib/postgresql/data
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "damper", "-d", "damper"]
      interval: 5s
      timeout: 3s
      retries: 10

volumes:
  postgres-data:
