# One image for the API (default command) and the worker (`python -m worker`); `damper db upgrade`
# applies the migrations. docker-compose.yml runs all three from this image.

# --- builder: install the project (not editable) and its dependencies into a virtual environment.
# numpy, scipy, numba/llvmlite and psycopg[binary] ship manylinux wheels, so no compiler is needed.
FROM python:3.11-slim AS builder

ENV PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PIP_NO_CACHE_DIR=1
RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH

WORKDIR /src
COPY pyproject.toml README.md requirements.lock ./
COPY app ./app
COPY worker ./worker
# Non-editable: the code and the Alembic migrations (package data of app.storage) are copied into
# site-packages, so the runtime stage needs nothing from /src. The check runs from / so that it
# imports the installed package, not ./app.
# The exact versions of requirements.lock (hashes checked), then the project without resolving again.
RUN pip install --no-cache-dir --require-hashes -r requirements.lock \
    && pip install --no-cache-dir --no-deps . \
    && cd / && python -c "import app.storage.migrate as m; assert (m.MIGRATIONS / 'script.py.mako').is_file(); assert (m.MIGRATIONS / 'alembic.ini').is_file()"

# --- runtime
FROM python:3.11-slim AS runtime

# numba's parallel kernels need a thread-safe threading layer: without libgomp (not in slim) numba
# falls back to "workqueue", which aborts the process when two threads solve at once (the API
# solves sweep runs in its thread pool). NUMBA_THREADING_LAYER=threadsafe fails loudly instead.
RUN apt-get update \
    && apt-get install --yes --no-install-recommends libgomp1 \
    && rm -rf /var/lib/apt/lists/*

# NUMBA_CACHE_DIR: the installed package is read-only for the damper user, so numba's on-disk
# cache of compiled kernels goes to a writable directory.
ENV PYTHONUNBUFFERED=1 \
    PYTHONDONTWRITEBYTECODE=1 \
    PATH=/opt/venv/bin:$PATH \
    NUMBA_CACHE_DIR=/tmp/numba-cache \
    NUMBA_THREADING_LAYER=threadsafe

RUN groupadd --system --gid 10001 damper \
    && useradd --system --uid 10001 --gid damper --home-dir /app --no-create-home --shell /usr/sbin/nologin damper

COPY --from=builder /opt/venv /opt/venv

# /app holds no code (it is in /opt/venv); it is the service user's home and writable only so
# that the default SQLite file (DATA_DIR = ~/.local/share/damper) works when the image is run
# without DATABASE_URL.
WORKDIR /app
RUN chown damper:damper /app

USER 10001:10001

EXPOSE 8000

# The API's liveness; the worker and migrate services of docker-compose.yml switch it off.
HEALTHCHECK --interval=30s --timeout=5s --start-period=30s --retries=3 \
    CMD ["python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/v1/health', timeout=4).status == 200 else 1)"]

CMD ["uvicorn", "app.main:app", "--host", "0.0.0.0", "--port", "8000"]
