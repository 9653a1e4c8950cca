#!/usr/bin/env bash
# Renders a particle snapshot to PNG: scripts/render_particles.py (options: --help) under
# a virtual X display (xvfb-run), since Debian's ParaView and VTK draw only through X.
# The script needs only VTK's Python modules, so it runs under ParaView's pvbatch with
# the python3-paraview modules that scripts/setup.sh unpacks into .deps/ (apt cannot
# install them beside libvtk9-dev), with an apt-installed python3-paraview, or else
# under Debian's python3 with python3-vtk9 (which libvtk9-dev brings).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
unpacked="$here/../.deps/python3-paraview/usr/lib/python3/dist-packages"
if command -v pvbatch >/dev/null && [ -d "$unpacked/paraview" ]; then
  export PYTHONPATH="$unpacked${PYTHONPATH:+:$PYTHONPATH}"
  runner=pvbatch
elif command -v pvbatch >/dev/null && /usr/bin/python3 -c 'import paraview' 2>/dev/null; then
  runner=pvbatch
else
  runner=/usr/bin/python3
fi
echo "render_particles: running under $runner"
exec xvfb-run -a "$runner" "$here/render_particles.py" "$@"
