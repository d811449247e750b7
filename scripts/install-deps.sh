#!/usr/bin/env bash
# Installs the Debian 12 packages sarnwalk needs to build, test and render, only those missing.
# Safe to run twice; runs `apt-get update` only when something has to be installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libmujoco-dev libqhull-dev
  libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  liblodepng-dev libosmesa6-dev
  ffmpeg python3-matplotlib clang-format
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
