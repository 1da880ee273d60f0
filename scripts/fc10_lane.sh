#!/usr/bin/env bash
# FreeCAD 1.0 lane: a Debian 13 (trixie) root with FreeCAD 1.0.x, cached outside the
# repository, in which the test levels run under chroot.
#   scripts/fc10_lane.sh            create the root once (if missing; packages the root lacks
#                                   are installed into it) and run every level: core and
#                                   headless through FreeCAD's own runner
#                                   (freecadcmd -t nurbs_wb.test_suite), then the GUI under Xvfb
#   scripts/fc10_lane.sh --setup    only create/complete the root
#   scripts/fc10_lane.sh --pytest ARGS...   run only `python3 -m pytest ARGS` in the root
#   scripts/fc10_lane.sh --gui      run only the GUI level
# Cache location: $NURBS_WB_FC10_ROOT (default /var/cache/nurbs_wb/fc10-root).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
ROOTFS=${NURBS_WB_FC10_ROOT:-/var/cache/nurbs_wb/fc10-root}
MNT=/mnt/nurbs_wb
log() { echo "[fc10] $*"; }

need_root() {
  if [ "$(id -u)" != 0 ]; then echo "[fc10] must run as root (debootstrap/chroot)"; exit 2; fi
}

# the root's packages: FreeCAD (freecad-python3 has both freecadcmd and the GUI), the test
# tools, and the X server of the GUI level
PACKAGES="freecad-python3 python3-numpy python3-scipy python3-pytest python3-matplotlib python3-hypothesis xvfb xauth"

missing_packages() {  # the PACKAGES not installed in the root
  local p
  for p in $PACKAGES; do
    chroot "$ROOTFS" dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" \
      || echo "$p"
  done
}

setup_root() {
  if [ -f "$ROOTFS/.nurbs_wb_ready" ] && [ "$(cat "$ROOTFS/.nurbs_wb_ready")" = "$PACKAGES" ]; then
    return 0
  fi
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
  local missing; missing=$(missing_packages | tr '\n' ' ')
  if [ -n "${missing// /}" ]; then
    log "installing into the root: $missing"
    chroot "$ROOTFS" /usr/bin/env DEBIAN_FRONTEND=noninteractive bash -c \
      "apt-get update -qq && apt-get install -y -qq --no-install-recommends $missing" \
      > "$ROOTFS.apt.log" 2>&1 || { tail -20 "$ROOTFS.apt.log"; umount_all; exit 1; }
    log "package install took $((SECONDS - t1)) s"
  fi
  umount_all
  echo "$PACKAGES" > "$ROOTFS/.nurbs_wb_ready"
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

lock_lane() {
  # one lane at a time: several checkouts (worktrees) share the cached root and its mount point
  [ -n "${LANE_LOCKED:-}" ] && return 0
  exec 9>"$ROOTFS.lock"
  flock 9
  LANE_LOCKED=1
}

in_root() {  # run a shell command line in the root, in this checkout, with a clean environment
  chroot "$ROOTFS" /usr/bin/env -i HOME=/root PATH=/usr/bin:/bin LANG=C.UTF-8 \
    FREECAD_LIB="$FCLIB" MPLBACKEND=Agg NURBS_WB_OUT="$MNT/out/fc10" \
    NURBS_WB_GUI_TESTS="${NURBS_WB_GUI_TESTS:-}" bash -c "cd $MNT && $1"
}

run_tests() {
  # $1: "all" (default), "gui", or a shell-quoted pytest argument string
  need_root
  lock_lane
  mount_all
  trap umount_all EXIT
  FCLIB=$(chroot "$ROOTFS" bash -c 'ls -d /usr/lib/freecad-python3/lib /usr/lib/freecad/lib 2>/dev/null | head -1')
  log "FreeCAD: $(chroot "$ROOTFS" /usr/bin/env FREECAD_USER_HOME=/tmp/fc10home python3 -c "import sys; sys.path.append('$FCLIB'); import FreeCAD; print('.'.join(FreeCAD.Version()[:3]))" 2>/dev/null | tail -1)"
  case "${1:-all}" in
    all)
      # the core and headless levels through FreeCAD's own test runner, then the GUI level;
      # run.sh prints each level's summary and returns non-zero if one failed
      local t0=$SECONDS rc=0
      in_root "./run.sh test-suite" || rc=1
      log "test suite (core + headless) took $((SECONDS - t0)) s"
      local t1=$SECONDS
      in_root "./run.sh test-gui" || rc=1
      log "GUI level took $((SECONDS - t1)) s"
      return $rc ;;
    gui) in_root "./run.sh test-gui" ;;
    *) in_root "python3 -m pytest -p no:cacheprovider $1" ;;
  esac
}

case "${1:-}" in
  --setup) need_root; lock_lane; setup_root ;;
  --pytest) shift; need_root; lock_lane; setup_root; run_tests "$(printf '%q ' "$@")" ;;
  --gui) need_root; lock_lane; setup_root; run_tests gui ;;
  *) need_root; lock_lane; setup_root; run_tests all ;;
esac
