# Sourced by the scripts: what Open MPI and the Debian OpenFOAM binaries need at run time.
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
if [ "$(id -u)" = 0 ]; then
  # Open MPI refuses root unless told; CI and these machines run as root.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
