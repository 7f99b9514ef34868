#!/usr/bin/env bash
# Sets up everything sortbot needs on a fresh Debian 12 machine (run as root, or with sudo).
# Idempotent: a second run only checks. Installs Debian packages with apt and Python packages
# with pip; where the system Python refuses pip (PEP 668), it makes a .venv in the project and
# links the `sortbot` command into /usr/local/bin.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"

APT_PACKAGES=(wordnet-base libusb-1.0-0 iproute2)  # iproute2: ip netns and tc for the three-host tests
APT_PACKAGES+=(espeak-ng libportaudio2)  # speech: synthesis and the sound devices
APT_PACKAGES+=(chromium)  # the web console's browser tests: Playwright drives Debian's Chromium
# PCL, only for the perception bench's reference column and the parity test (~1 GB download
# with VTK, Boost and Qt, several GB installed): asked for with SORTBOT_WITH_PCL=1
if [ "${SORTBOT_WITH_PCL:-0}" = "1" ]; then APT_PACKAGES+=(libpcl-dev g++ pkg-config); fi
need_pip_fallback=0
if [ -z "${PYTHON:-}" ] && [ ! -x .venv/bin/python ]; then
  if ! python3 -m pip --version >/dev/null 2>&1 || \
     [ -f "$(python3 -c 'import sysconfig; print(sysconfig.get_path("stdlib"))')/EXTERNALLY-MANAGED" ]; then
    need_pip_fallback=1
    APT_PACKAGES+=(python3-venv python3-pip python3-dev)
  fi
fi

missing=()
for pkg in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi

if [ "$need_pip_fallback" -eq 1 ]; then
  python3 -m venv .venv
fi
PY="$(bash scripts/python.sh)"
"$PY" -m pip install -q --disable-pip-version-check --root-user-action=ignore -c constraints.txt -e ".[dev]"
if [ -x .venv/bin/sortbot ] && ! command -v sortbot >/dev/null 2>&1; then
  $SUDO ln -sf "$root/.venv/bin/sortbot" /usr/local/bin/sortbot
fi
command -v pyenv >/dev/null 2>&1 && pyenv rehash || true
# Compile the perception kernels now: numba's cache, then one module compiled ahead of time, so
# that a fresh process's first frame pays neither numba's start-up nor the compiling
# (docs/perception.md "Start-up"); without a C compiler numba's cache still serves.
"$PY" -m sortbot.perception.aot || echo "(perception kernels: numba's cache only)"
# Index CC-CEDICT (the Chinese-English bridge) and the Cilin thesaurus into the cache now, not
# at the first Chinese session.
"$PY" -c "from sortbot.language.cedict import load_cedict; load_cedict()" || echo "(CC-CEDICT: indexed on first use)"
"$PY" -c "from sortbot.language.zh.pinyin import load_pinyin; load_pinyin()" || echo "(pinyin readings: indexed on first use)"
"$PY" -c "from sortbot.language.zh import ChineseLanguage; ChineseLanguage()" || echo "(Cilin: indexed on first use)"
# Byte-compile the package: a shell with PYTHONDONTWRITEBYTECODE set would otherwise compile
# every module again on each start (half a second of a session's start).
"$PY" -m compileall -q src >/dev/null || echo "(not byte-compiled: modules compile at each start)"
echo "sortbot is set up: try 'sortbot chat --scene data/scenes/platform.xml'"
