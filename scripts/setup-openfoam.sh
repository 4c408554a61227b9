#!/bin/bash
# setup-openfoam.sh -- make the OpenFOAM v1912 headers and wmake available for building
# slmFoam against the Debian system libraries, then build of-solver/slmFoam.
#
# The Debian binary packages (openfoam, libopenfoam) ship libraries and utilities but no
# headers and no wmake. This script takes them from the Debian *source* package:
#
#   1. make sure a deb-src entry exists (derived from the configured deb entries)
#   2. apt-get source --download-only openfoam            -> $SLM_CACHE/openfoam/
#   3. extract only wmake/, src/, etc/, bin/, META-INFO/  -> $SLM_CACHE/openfoam/OpenFOAM-v1912
#   4. build wmake's own tools (wmake/src)
#   5. make the lnInclude folders slmFoam needs (read from of-solver/*/Make/options)
#   6. write $SLM_CACHE/openfoam/env.sh (build environment: headers from the cache,
#      libraries from /usr/lib and /usr/lib/openmpi-system)
#   3b. extract applications/solvers/multiphase/{VoF,interIsoFoam} (headers slmFoam reuses)
#   7. wmake of-solver/slmModels (libso), of-solver/slmFoam -> <repo>/build/{lib,bin}
#
# Idempotent: stages 1-6 leave stamp files and are skipped on later runs; stage 7 calls
# wmake, which rebuilds only what changed.
#
# Environment:  SLM_CACHE (default <repo>/.cache), SLM_JOBS (default nproc)
# Options:      --force   redo stages 3-6 (keeps the download)
#               --no-build   stop after stage 6
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
SLM_CACHE="${SLM_CACHE:-$REPO/.cache}"
mkdir -p "$SLM_CACHE"
SLM_CACHE="$(cd "$SLM_CACHE" && pwd -P)"
OFCACHE="$SLM_CACHE/openfoam"
OFSRC="$OFCACHE/OpenFOAM-v1912"
BUILD_BIN="$REPO/build/bin"
JOBS="${SLM_JOBS:-$(nproc 2>/dev/null || echo 1)}"

FORCE=0
BUILD=1
for arg in "$@"; do
    case "$arg" in
        --force) FORCE=1 ;;
        --no-build) BUILD=0 ;;
        -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
        *) echo "setup-openfoam: unknown option $arg" >&2; exit 2 ;;
    esac
done

mkdir -p "$OFCACHE"
# Stamp version: bump when the stages below change in a way that needs a redo.
STAMP_VER=1
stamp() { echo "$OFCACHE/.stamp-$1-v$STAMP_VER"; }
if [ "$FORCE" = 1 ]; then
    rm -f "$OFCACHE"/.stamp-extract-* "$OFCACHE"/.stamp-extract-vof-* "$OFCACHE"/.stamp-wmake-* "$OFCACHE"/.stamp-lninclude-* \
          "$OFCACHE"/.stamp-env-*
fi

ms() { echo $(( $(date +%s%N) / 1000000 )); }
fmt_s() { printf '%d.%03d s' $(( $1 / 1000 )) $(( $1 % 1000 )); }
T_ALL=$(ms)
T_STAGE=$T_ALL
stage_begin() { T_STAGE=$(ms); printf 'setup-openfoam: [%s] ' "$1"; }
stage_end() { printf '%s (%s)\n' "$1" "$(fmt_s $(( $(ms) - T_STAGE )))"; }

SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi

# ---------------------------------------------------------------------------------------
# 0. packages this script relies on
stage_begin packages
NEED_PKGS="openfoam libopenfoam openmpi-bin libopenmpi-dev flex bison dpkg-dev g++ make bzip2"
MISSING=""
for p in $NEED_PKGS; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        MISSING="$MISSING $p"
    fi
done
if [ -n "$MISSING" ]; then
    echo "installing:$MISSING"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $MISSING
fi
stage_end "ok"

# ---------------------------------------------------------------------------------------
# 1. deb-src entry
stage_begin deb-src
have_src_entry() {
    grep -qsE '^[[:space:]]*Types:.*deb-src' /etc/apt/sources.list.d/*.sources 2>/dev/null && return 0
    grep -qsE '^[[:space:]]*deb-src[[:space:]]' /etc/apt/sources.list /etc/apt/sources.list.d/*.list \
        2>/dev/null && return 0
    return 1
}
ADDED_SRC=0
if ! have_src_entry; then
    shopt -s nullglob
    deb822=(/etc/apt/sources.list.d/*.sources)
    shopt -u nullglob
    if [ ${#deb822[@]} -gt 0 ]; then
        # deb822 format: copy every stanza, "Types: deb" -> "Types: deb-src"
        cat "${deb822[@]}" | sed -E 's/^Types:[[:space:]]*deb[[:space:]]*$/Types: deb-src/' \
            | $SUDO tee /etc/apt/sources.list.d/slm-couple-src.sources >/dev/null
    fi
    if [ -f /etc/apt/sources.list ] && grep -qE '^[[:space:]]*deb[[:space:]]' /etc/apt/sources.list; then
        # one-line format
        sed -nE 's/^[[:space:]]*deb([[:space:]])/deb-src\1/p' /etc/apt/sources.list \
            | $SUDO tee /etc/apt/sources.list.d/slm-couple-src.list >/dev/null
    fi
    ADDED_SRC=1
fi
if [ "$ADDED_SRC" = 1 ] || ! apt-cache showsrc openfoam 2>/dev/null | grep -q '^Package: openfoam'; then
    $SUDO apt-get update -qq
fi
stage_end "ok"

# ---------------------------------------------------------------------------------------
# 2. download the source package
stage_begin download
shopt -s nullglob
ORIG=("$OFCACHE"/openfoam_*.orig.tar.*)
shopt -u nullglob
if [ ${#ORIG[@]} -eq 0 ] || [ ! -f "$(stamp download)" ]; then
    (cd "$OFCACHE" && apt-get source --download-only -qq openfoam 2>&1 | grep -v "unsandboxed as root" || true)
    shopt -s nullglob
    ORIG=("$OFCACHE"/openfoam_*.orig.tar.*)
    shopt -u nullglob
    [ ${#ORIG[@]} -gt 0 ] || { echo "no openfoam orig tarball downloaded" >&2; exit 1; }
    touch "$(stamp download)"
    stage_end "$(basename "${ORIG[0]}")"
else
    stage_end "cached $(basename "${ORIG[0]}")"
fi
ORIG="${ORIG[0]}"

# ---------------------------------------------------------------------------------------
# 3. extract only what building an application needs
stage_begin extract
if [ ! -f "$(stamp extract)" ]; then
    rm -rf "$OFSRC"
    mkdir -p "$OFSRC"
    # top-level members only (no '*' across '/'): wmake src etc bin META-INFO
    tar -xf "$ORIG" -C "$OFSRC" --strip-components=1 \
        --wildcards --no-wildcards-match-slash \
        '*/wmake' '*/src' '*/etc' '*/bin' '*/META-INFO'
    touch "$(stamp extract)"
    stage_end "$(du -sh "$OFSRC" | cut -f1)"
else
    stage_end "cached"
fi

# 3b. the VoF solvers' shared headers that slmFoam uses as they are (interIsoFoam's
#     alphaControls.H, VoF's alphaCourantNo.H): applications/solvers/multiphase/{VoF,interIsoFoam}
stage_begin extract-vof
if [ ! -f "$(stamp extract-vof)" ]; then
    tar -xf "$ORIG" -C "$OFSRC" --strip-components=1 \
        --wildcards --no-wildcards-match-slash \
        '*/applications/solvers/multiphase/VoF' '*/applications/solvers/multiphase/interIsoFoam'
    touch "$(stamp extract-vof)"
    stage_end "applications/solvers/multiphase/{VoF,interIsoFoam}"
else
    stage_end "cached"
fi

# ---------------------------------------------------------------------------------------
# 6 (written early, used by 4, 5 and 7). build environment
ENVSH="$OFCACHE/env.sh"
write_env() {
    cat > "$ENVSH" <<EOF
# Generated by scripts/setup-openfoam.sh -- build environment for wmake against the Debian
# OpenFOAM v1912 system libraries (headers and wmake from the source package in the cache).
# Source it before wmake. To RUN Debian's OpenFOAM binaries (and slmFoam), OpenFOAM needs
# WM_PROJECT_DIR pointing at an etc/ folder: /usr/share/openfoam (set SLM_OF_RUNTIME=1
# before sourcing to get the run-time setting instead of the source tree).
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export WM_PROJECT_DIR="$OFSRC"
export WM_DIR="$OFSRC/wmake"
export WM_ARCH=linux64
export WM_ARCH_OPTION=64
export WM_COMPILER=Gcc
export WM_COMPILER_TYPE=system
export WM_COMPILER_LIB_ARCH=64
export WM_COMPILE_OPTION=Opt
export WM_PRECISION_OPTION=DP
export WM_LABEL_SIZE=32
export WM_LABEL_OPTION=Int32
export WM_OPTIONS=linux64GccDPInt32Opt
export WM_OSTYPE=POSIX
export WM_MPLIB=SYSTEMOPENMPI
export WM_NCOMPPROCS=$JOBS
export WM_PROJECT_USER_DIR="$REPO/build"
export FOAM_MPI=openmpi-system
export MPI_ARCH_PATH=/usr/lib/x86_64-linux-gnu/openmpi
export FOAM_SRC="$OFSRC/src"
export FOAM_ETC="$OFSRC/etc"
export FOAM_LIBBIN=/usr/lib
export FOAM_EXT_LIBBIN=/usr/lib
export FOAM_USER_LIBBIN="$REPO/build/lib"
export FOAM_APPBIN="$BUILD_BIN"
export FOAM_USER_APPBIN="$BUILD_BIN"
export FOAM_SITE_APPBIN="$BUILD_BIN"
export FOAM_SITE_LIBBIN="$REPO/build/lib"
export LIB_SRC="$OFSRC/src"
case ":\$PATH:" in
    *":$OFSRC/wmake:"*) ;;
    *) export PATH="$BUILD_BIN:$OFSRC/wmake:$OFSRC/bin:\$PATH" ;;
esac
case ":\${LD_LIBRARY_PATH:-}:" in
    *":/usr/lib/openmpi-system:"*) ;;
    *) export LD_LIBRARY_PATH="/usr/lib/openmpi-system\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}" ;;
esac
if [ "\${SLM_OF_RUNTIME:-0}" = 1 ]; then
    export WM_PROJECT_DIR=/usr/share/openfoam
    export FOAM_ETC=/usr/share/openfoam/etc
fi
EOF
}
stage_begin env
if [ ! -f "$(stamp env)" ] || [ ! -f "$ENVSH" ]; then
    write_env
    # wmake links with -L\$WM_PROJECT_DIR/platforms/\$WM_OPTIONS/lib: point it at the system libs
    mkdir -p "$OFSRC/platforms/linux64GccDPInt32Opt"
    ln -sfn /usr/lib "$OFSRC/platforms/linux64GccDPInt32Opt/lib"
    touch "$(stamp env)"
    stage_end "wrote $ENVSH"
else
    stage_end "cached"
fi
# shellcheck disable=SC1090
source "$ENVSH"

# ---------------------------------------------------------------------------------------
# 4. wmake's own tools (lemon, wmkdepend)
stage_begin wmake-tools
if [ ! -f "$(stamp wmake)" ] || [ ! -x "$OFSRC/platforms/tools/linux64Gcc/wmkdepend" ]; then
    "$OFSRC/wmake/src/Allmake" -s >/dev/null
    touch "$(stamp wmake)"
    stage_end "built $(ls "$OFSRC/platforms/tools/linux64Gcc" | tr '\n' ' ')"
else
    stage_end "cached"
fi

# ---------------------------------------------------------------------------------------
# 5. lnInclude folders: OpenFOAM, OSspecific/POSIX and every $(LIB_SRC)/.../lnInclude that
#    the of-solver applications' Make/options ask for.
stage_begin lnInclude
LNDIRS="OpenFOAM OSspecific/POSIX"
for opt in "$REPO"/of-solver/*/Make/options; do
    [ -f "$opt" ] || continue
    LNDIRS="$LNDIRS $(grep -oE '\$\(LIB_SRC\)/[A-Za-z0-9_/]+/lnInclude' "$opt" \
        | sed -e 's#^\$(LIB_SRC)/##' -e 's#/lnInclude$##' | tr '\n' ' ')"
done
KEY=$(echo "$LNDIRS" | tr ' ' '\n' | sort -u | tr '\n' ' ')
LNSTAMP="$(stamp lninclude)"
if [ ! -f "$LNSTAMP" ] || [ "$(cat "$LNSTAMP")" != "$KEY" ]; then
    n=0
    for d in $KEY; do
        if [ ! -d "$FOAM_SRC/$d" ]; then
            echo "setup-openfoam: no such source folder src/$d" >&2; exit 1
        fi
        if [ ! -d "$FOAM_SRC/$d/lnInclude" ]; then
            wmakeLnInclude -silent "$FOAM_SRC/$d" >/dev/null 2>&1
        fi
        n=$((n + 1))
    done
    echo "$KEY" > "$LNSTAMP"
    stage_end "$n folders"
else
    stage_end "cached"
fi

# ---------------------------------------------------------------------------------------
# 7. build the slmModels library, then slmFoam (it links the library)
if [ "$BUILD" = 1 ]; then
    mkdir -p "$BUILD_BIN" "$REPO/build/lib"
    # build_target NAME DIR WMAKE_TARGET ARTEFACT
    build_target() {
        local name=$1 dir=$2 target=$3 artefact=$4
        stage_begin "$name"
        local log="$REPO/build/$name-wmake.log"
        run() { (cd "$dir" && wmake -j"$JOBS" $target) > "$log" 2>&1; }
        failed() {
            echo "FAILED"
            tail -n 40 "$log" >&2
            echo "setup-openfoam: wmake failed, full log in $log" >&2
            exit 1
        }
        if ! run; then
            if grep -qE 'No rule to make target|fatal error: .*\.H: No such file' "$log"; then
                # a header was added, removed or renamed: stale lnInclude links or
                # dependency files, build afresh
                rm -rf "$dir/Make/$WM_OPTIONS" "$dir/lnInclude"
                run || failed
            else
                failed
            fi
        fi
        [ -e "$artefact" ] || { echo "FAILED: no $artefact" >&2; exit 1; }
        stage_end "$artefact"
    }
    build_target slmModels "$REPO/of-solver/slmModels" libso "$REPO/build/lib/libslmModels.so"
    build_target slmFoam "$REPO/of-solver/slmFoam" "" "$BUILD_BIN/slmFoam"
fi

echo "setup-openfoam: total $(fmt_s $(( $(ms) - T_ALL )))"
