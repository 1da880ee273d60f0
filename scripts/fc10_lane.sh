#!/usr/bin/env bash
# FreeCAD 1.0 lane: a Debian 13 (trixie) root with freecad-python3 1.0.x, cached outside the
# repository, in which the core and headless FreeCAD test levels run under chroot.
#   scripts/fc10_lane.sh            create the root once (if missing) and run the tests
#   scripts/fc10_lane.sh --setup    only create the root
#   scripts/fc10_lane.sh --pytest ARGS...   run only `python3 -m pytest ARGS` in the root
# Cache location: $NURBS_WB_FC10_ROOT (default /var/cache/nurbs_wb/fc10-root).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
ROOTFS=${NURBS_WB_FC10_ROOT:-/var/cache/nurbs_wb/fc10-root}
MNT=/mnt/nurbs_wb
log() { echo "[fc10] $*"; }

need_root() {
  if [ "$(id -u)" != 0 ]; then echo "[fc10] must run as root (debootstrap/chroot)"; exit 2; fi
}

setup_root() {
  if [ -f "$ROOTFS/.nurbs_wb_ready" ]; then return 0; fi
  need_root
  command -v debootstrap >/dev/null || { apt-get update -qq; DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap; }
  local t0=$SECONDS
  if [ ! -x "$ROOTFS/usr/bin/apt-get" ]; then
    rm -rf "$ROOTFS"; mkdir -p "$ROOTFS"
    log "debootstrap trixie -> $ROOTFS"
    debootstrap --variant=minbase trixie "$ROOTFS" http://deb.debian.org/debian > "$ROOTFS.debootstrap.log" 2>&1 \
      || { tail -20 "$ROOTFS.debootstrap.log"; exit 1; }
    log "debootstrap took $((SECONDS - t0)) s"
  fi
  mount_all
  local t1=$SECONDS
  cp /etc/resolv.conf "$ROOTFS/etc/resolv.conf" 2>/dev/null || true
  chroot "$ROOTFS" /usr/bin/env DEBIAN_FRONTEND=noninteractive bash -c \
    "apt-get update -qq && apt-get install -y -qq --no-install-recommends freecad-python3 python3-numpy python3-scipy python3-pytest python3-matplotlib python3-hypothesis" \
    > "$ROOTFS.apt.log" 2>&1 || { tail -20 "$ROOTFS.apt.log"; umount_all; exit 1; }
  log "package install took $((SECONDS - t1)) s"
  umount_all
  touch "$ROOTFS/.nurbs_wb_ready"
}

mount_all() {
  mkdir -p "$ROOTFS/proc" "$ROOTFS$MNT" "$ROOTFS/dev"
  mountpoint -q "$ROOTFS/proc" || mount -t proc proc "$ROOTFS/proc"
  mountpoint -q "$ROOTFS/dev" || mount --bind /dev "$ROOTFS/dev"
  # always this checkout (a stale mount of another checkout must not be tested instead)
  mountpoint -q "$ROOTFS$MNT" && umount -l "$ROOTFS$MNT"
  mount --bind "$REPO" "$ROOTFS$MNT"
  # the project's shared folder (specs, data) sits beside the repository
  if [ -d "$REPO/../shared" ]; then
    mkdir -p "$ROOTFS$MNT/../shared"
    mountpoint -q "$ROOTFS$MNT/../shared" || mount --bind "$REPO/../shared" "$ROOTFS$MNT/../shared"
  fi
}

umount_all() {
  for m in "$ROOTFS$MNT/../shared" "$ROOTFS$MNT" "$ROOTFS/dev" "$ROOTFS/proc"; do
    mountpoint -q "$m" && umount -l "$m" || true
  done
}

# ensure_packages: a root cached before a package joined the list gets it now
ensure_packages() {
  local missing=()
  chroot "$ROOTFS" python3 -c "import hypothesis" >/dev/null 2>&1 || missing+=(python3-hypothesis)
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing into the cached root: ${missing[*]}"
  cp /etc/resolv.conf "$ROOTFS/etc/resolv.conf" 2>/dev/null || true
  chroot "$ROOTFS" /usr/bin/env DEBIAN_FRONTEND=noninteractive bash -c \
    "apt-get update -qq && apt-get install -y -qq --no-install-recommends ${missing[*]}" \
    >> "$ROOTFS.apt.log" 2>&1 || { tail -20 "$ROOTFS.apt.log"; return 1; }
}

run_tests() {
  # $1 (optional): a shell-quoted pytest argument string; default = the two test levels
  local cmd="rc=0; python3 -m pytest -q -p no:cacheprovider tests/core || rc=1; python3 -m pytest -q -p no:cacheprovider tests/freecad || rc=1; exit \$rc"
  if [ -n "${1:-}" ]; then cmd="python3 -m pytest -p no:cacheprovider $1"; fi
  need_root
  # one lane at a time: several checkouts (worktrees) share the cached root and its mount point
  exec 9>"$ROOTFS.lock"
  flock 9
  mount_all
  trap umount_all EXIT
  ensure_packages
  local fclib
  fclib=$(chroot "$ROOTFS" bash -c 'ls -d /usr/lib/freecad-python3/lib /usr/lib/freecad/lib 2>/dev/null | head -1')
  log "FreeCAD: $(chroot "$ROOTFS" /usr/bin/env FREECAD_USER_HOME=/tmp/fc10home python3 -c "import sys; sys.path.append('$fclib'); import FreeCAD; print('.'.join(FreeCAD.Version()[:3]))" 2>/dev/null | tail -1)"
  chroot "$ROOTFS" /usr/bin/env -i HOME=/root PATH=/usr/bin:/bin FREECAD_LIB="$fclib" MPLBACKEND=Agg \
    bash -c "cd $MNT && $cmd"
}

case "${1:-}" in
  --setup) setup_root ;;
  --pytest) shift; setup_root; run_tests "$(printf '%q ' "$@")" ;;
  *) setup_root; run_tests ;;
esac
