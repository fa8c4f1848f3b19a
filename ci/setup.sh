#!/usr/bin/env bash
# Installs the Debian packages Wingbeat needs, only those that are missing.
# Non-interactive and idempotent: a second run installs nothing.
#   bash ci/setup.sh           what builds, runs and tests Wingbeat
#   bash ci/setup.sh render    also ParaView and a virtual X server, for the rendered flow
#                              pictures (app/scripts/render_flow.sh; 140 MB, about 800 MB installed)
#   bash ci/setup.sh slurm     also Slurm and munge, for the campaign's Slurm launcher and its test
#                              (tests/app/campaign_slurm_test.sh starts a one-node cluster)
# (several extras at once: bash ci/setup.sh render slurm)
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libfftw3-dev libfftw3-mpi-dev
  libopenmpi-dev openmpi-bin
  libhdf5-openmpi-dev hdf5-tools
  libeigen3-dev libboost-dev
  libgtest-dev libbenchmark-dev
  gcovr
  python3-numpy python3-matplotlib python3-h5py
  procps util-linux
  clang libclang-rt-14-dev libomp-dev
)
for extra in "$@"; do
  case $extra in
    render) packages+=(paraview python3-paraview xvfb xauth) ;;
    slurm) packages+=(slurm-wlm munge) ;;
    *) echo "setup: unknown extra '$extra' (allowed: render, slurm)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
