#!/usr/bin/env bash
# Installs the Debian 12 packages pssray builds against (as root), skipping apt when all are
# present. --no-install-recommends matters: PCL's recommends pull in systemd, GTK and more.
set -euo pipefail
packages=(cmake g++ make ninja-build pkg-config libeigen3-dev libpcl-dev libopenexr-dev libimath-dev
  libtinygltf-dev doctest-dev libtbb-dev libembree-dev libstb-dev libnanoflann-dev
  libcli11-dev nlohmann-json3-dev povray-includes povray-doc libtinyobjloader-dev libfreetype-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
