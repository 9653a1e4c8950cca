#!/usr/bin/env bash
# Installs the Debian packages Surge builds and tests with, if any is missing.
# Idempotent and quiet when everything is there.
#
# ParaView's Python modules (Debian python3-paraview) conflict with python3-vtk9, which
# libvtk9-dev (our build dependency) requires: apt cannot install both. So python3-paraview
# is never apt-installed here (that would remove libvtk9-dev); its .deb is downloaded from
# the Debian archive and unpacked into .deps/python3-paraview/ in the repository, and
# scripts/render_particles.sh puts it on PYTHONPATH for ParaView's pvbatch.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libode-dev libhdf5-dev libvtk9-dev libcgal-dev libgmp-dev libmpfr-dev
  libgtest-dev libtinyxml2-dev libcli11-dev nlohmann-json3-dev
  python3 python3-numpy python3-h5py python3-matplotlib
  paraview xvfb xauth
  slurm-wlm munge
)

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
updated=0
apt_update() { [ $updated -eq 1 ] || { $SUDO apt-get update -qq; updated=1; }; }

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt_update
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ParaView's Python modules, unpacked beside the repository (see above).
pvdir="$root/.deps/python3-paraview"
if [ ! -d "$pvdir/usr/lib/python3/dist-packages/paraview" ]; then
  echo "setup: unpacking python3-paraview into $pvdir"
  apt_update
  tmp="$(mktemp -d)"
  chmod 777 "$tmp"   # apt's download user (_apt) writes there
  (cd "$tmp" && apt-get download -qq python3-paraview >/dev/null 2>&1)
  mkdir -p "$pvdir"
  dpkg-deb -x "$tmp"/python3-paraview_*.deb "$pvdir"
  rm -rf "$tmp"
fi
[ ${#missing[@]} -gt 0 ] && echo "setup: done"
exit 0
