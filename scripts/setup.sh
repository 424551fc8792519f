#!/usr/bin/env bash
# Installs the Debian packages that building and testing propload need. Idempotent: packages
# already present are skipped, and nothing is installed when all are there. Uses sudo only when
# not already root.
set -euo pipefail

packages=(g++ cmake make pkg-config libeigen3-dev libhdf5-dev hdf5-tools
          libboost-program-options-dev libboost-test-dev libexpat1-dev libxml2-utils
          xfoil python3 python3-numpy python3-h5py python3-matplotlib python3-scipy
          python3-dev pybind11-dev python3-pytest)
if [[ "${PROPLOAD_MPI:-0}" == "1" ]]; then
  packages+=(openmpi-bin libopenmpi-dev libhdf5-openmpi-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if [[ "$(id -u)" != "0" ]]; then as_root=(sudo); fi
echo "setup: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
