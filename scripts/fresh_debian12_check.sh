#!/usr/bin/env bash
# Developer check: run the README's two commands in a brand-new Debian 12 root (debootstrap
# bookworm, minbase) on a fresh clone of this repository, and time them.  Needs root.
#   scripts/fresh_debian12_check.sh [ROOT_DIR [COMMAND...]]
#       ROOT_DIR default /var/tmp/nurbs_wb-fresh-bookworm; COMMANDs default "demo test"
#       (the first one pays for installing FreeCAD)
# The root is recreated on every run; nothing outside it is changed.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
ROOTFS=${1:-/var/tmp/nurbs_wb-fresh-bookworm}
shift || true
COMMANDS=("${@:-demo}")
[ $# -gt 0 ] || COMMANDS=(demo test)
cleanup() {
  for m in "$ROOTFS/dev/pts" "$ROOTFS/dev" "$ROOTFS/proc" "$ROOTFS/sys"; do
    mountpoint -q "$m" && umount -l "$m" || true
  done
}
trap cleanup EXIT
cleanup
rm -rf "$ROOTFS"; mkdir -p "$ROOTFS"
t0=$SECONDS
debootstrap --variant=minbase bookworm "$ROOTFS" http://deb.debian.org/debian > "$ROOTFS.log" 2>&1
echo "[fresh] debootstrap bookworm: $((SECONDS - t0)) s"
mount -t proc proc "$ROOTFS/proc"; mount --bind /dev "$ROOTFS/dev"; mount --bind /dev/pts "$ROOTFS/dev/pts"
mount -t sysfs sys "$ROOTFS/sys"
cp /etc/resolv.conf "$ROOTFS/etc/resolv.conf"
chroot "$ROOTFS" bash -c "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq git ca-certificates >/dev/null"
git clone -q "$REPO" "$ROOTFS/root/NurbsWB"
for cmd in "${COMMANDS[@]}"; do
  t1=$SECONDS
  chroot "$ROOTFS" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
    bash -c "cd /root/NurbsWB && ./run.sh $cmd" > "$ROOTFS.$cmd.log" 2>&1 && rc=0 || rc=$?
  echo "[fresh] ./run.sh $cmd: rc=$rc, $((SECONDS - t1)) s (log $ROOTFS.$cmd.log)"
  tail -3 "$ROOTFS.$cmd.log" | sed 's/^/[fresh]   /'
done
