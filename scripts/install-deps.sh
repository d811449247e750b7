#!/usr/bin/env bash
# Installs what sarnwalk needs to build, test, render and check its report, only what is missing:
#   1. the Debian 12 packages below;
#   2. the project's Python virtual environment .venv/ with the exact versions of
#      scripts/requirements.txt (MuJoCo's official package among them: the C++ core links its
#      shared library and headers, see cmake/mujoco.cmake).
# Safe to run twice; runs `apt-get update` only when a Debian package has to be installed, and pip
# only when the requirements changed since the last install (a stamp in .venv/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

packages=(
  build-essential cmake pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  liblodepng-dev libosmesa6-dev
  ffmpeg python3-matplotlib python3-venv python3-dev clang-format
  clang libclang-rt-14-dev
  # the report page's check (tools/report/check_page.py): a headless browser, and scipy for the
  # empty-image test (numpy and PIL come with python3-matplotlib)
  chromium python3-scipy
  # the live viewer's test (sarnwalk.view) runs under a virtual X server
  xvfb
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages present"
else
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

venv="$root/.venv"
requirements="$root/scripts/requirements.txt"
stamp="$venv/.sarnwalk-requirements"
if [ ! -x "$venv/bin/python" ]; then
  echo "install-deps: creating the virtual environment $venv"
  /usr/bin/python3 -m venv "$venv"
fi
if ! cmp -s "$requirements" "$stamp"; then
  echo "install-deps: installing scripts/requirements.txt into .venv"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --require-virtualenv \
    -r "$requirements"
  cp "$requirements" "$stamp"
else
  echo "install-deps: .venv matches scripts/requirements.txt"
fi
echo "install-deps: done"
