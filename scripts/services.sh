# Sourced by the scripts: make sure the machine has what the service and its tests need.
# On a fresh Debian machine (as root) missing packages come from apt; elsewhere the message says
# what to install.

apt_install() {
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "installing Debian's $*"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
  else
    echo "missing: $* (install it with your package manager)" >&2
    return 1
  fi
}

redis_up() {  # $1: a redis:// URL
  "$VENV/bin/python" -c "import redis, sys; redis.Redis.from_url(sys.argv[1], socket_connect_timeout=1).ping()" "$1" \
    >/dev/null 2>&1
}

ensure_redis() {  # $1: a redis:// URL on this machine; started (and installed) when not answering
  redis_up "$1" && return 0
  command -v redis-server >/dev/null || apt_install redis-server
  local port
  port="$("$VENV/bin/python" -c "from urllib.parse import urlsplit; import sys; print(urlsplit(sys.argv[1]).port or 6379)" "$1")"
  mkdir -p var
  echo "starting redis-server on port $port (it keeps nothing; the database holds every result)"
  redis-server --daemonize yes --bind 127.0.0.1 --port "$port" --save "" --appendonly no \
    --dir "$PWD/var" --logfile "$PWD/var/redis.log"
  for _ in $(seq 50); do redis_up "$1" && return 0; sleep 0.1; done
  echo "redis-server did not start; see var/redis.log" >&2
  return 1
}

ensure_chromium() {  # the report test renders pages in headless Chromium
  command -v chromium >/dev/null && return 0
  echo "the report test renders its pages in headless Chromium, which is missing: installing Debian's" \
    "chromium with apt (about 110 packages, once)"
  apt_install chromium
}

ensure_walkthrough_tools() {  # the README's walk-through (and its test) call curl and jq
  local missing=()
  command -v curl >/dev/null || missing+=(curl)
  command -v jq >/dev/null || missing+=(jq)
  [ ${#missing[@]} = 0 ] && return 0
  echo "the README's walk-through, which a test runs, needs ${missing[*]}: installing Debian's with apt (one or two packages, once)"
  apt_install "${missing[@]}"
}
