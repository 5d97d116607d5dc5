#!/usr/bin/env bash
# make-initramfs.sh OUT.cpio SUITE BIN_DIR: the VM's whole root file system as one initramfs.
#   busybox (static), /init (init.sh), the suite's guest script as /suite.sh, the suite's
#   programs from BIN_DIR with their ldd closure, Mesa's EGL vendor (libEGL_mesa + glvnd's
#   50_mesa.json) and DRI drivers (kms_swrast, swrast) with their closure when a program
#   links libEGL, the suite's data
#   files (host paths, kept), files of the build (under /build) and of the source tree (under
#   /source), and the kernel modules the suite names with their dependencies (modprobe
#   --show-depends against the installed linux-image-amd64), in load order.
# The suite file says what it needs in header lines:  # modules: bochs
#                                                     # programs: kms_vm_check
#                                                     # data: /usr/share/fonts/...
#                                                     # build-files: data/map.blob
#                                                     # source-files: board/vm/board.toml
set -euo pipefail
out=$1 suite=$2 bin_dir=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
kver=$("$here/kernel.sh" version)
stage="$out.d"
rm -rf "$stage"
mkdir -p "$stage"/{usr/bin,usr/lib,usr/lib64,proc,sys,dev,tmp,run,etc}
ln -s usr/bin "$stage/bin"; ln -s usr/bin "$stage/sbin"; ln -s usr/lib "$stage/lib"; ln -s usr/lib64 "$stage/lib64"

header() { sed -n "s/^# $1: *//p" "$suite" | tr ' ' '\n' | sed '/^$/d'; }

copy_file() { # path: copied to the same (resolved) place, hard links kept for the DRI drivers
  local src=$1 dst
  dst="$stage$(readlink -f "$(dirname "$src")")/$(basename "$src")"
  [ -e "$dst" ] && return 0
  mkdir -p "$(dirname "$dst")"
  cp -L "$src" "$dst"
}

copy_libs() { # everything ldd says a binary or library needs
  local lib
  while read -r lib; do copy_file "$lib"; done < <(ldd "$1" 2>/dev/null | awk '/=> \//{print $3} /^\t\/lib/{print $1}')
}
copy_with_libs() { copy_file "$1"; copy_libs "$1"; }

cp /bin/busybox "$stage/usr/bin/busybox"
install -m 755 "$here/init.sh" "$stage/init"
install -m 755 "$suite" "$stage/suite.sh"
# Programs in /usr/bin only, without their debug info (guide-appliance: 107 MB with, 2.2 MB
# without): every MB of the initramfs costs unpack time under TCG.
for p in $(header programs); do
  copy_libs "$bin_dir/$p"
  objcopy --strip-debug "$bin_dir/$p" "$stage/usr/bin/$p"
done

# Mesa, when a program uses EGL: glvnd picks libEGL_mesa from its JSON; libgbm loads the DRI
# driver (kms_swrast on a KMS card, swrast surfaceless).
multiarch=/usr/lib/x86_64-linux-gnu
if [ -e "$stage$multiarch/libEGL.so.1" ]; then
  copy_with_libs "$multiarch/libEGL_mesa.so.0"
  copy_file /usr/share/glvnd/egl_vendor.d/50_mesa.json
  copy_with_libs "$multiarch/dri/kms_swrast_dri.so"
  ln -f "$stage$multiarch/dri/kms_swrast_dri.so" "$stage$multiarch/dri/swrast_dri.so"  # one megadriver
fi
for f in $(header data); do copy_file "$f"; done
copy_tree_file() { # root relative-path guest-dir
  [ -f "$1/$2" ] || { echo "make-initramfs: $1/$2 is missing" >&2; exit 1; }
  mkdir -p "$stage$3/$(dirname "$2")"
  cp -L "$1/$2" "$stage$3/$2"
}
for f in $(header build-files); do copy_tree_file "$(dirname "$bin_dir")" "$f" /build; done
for f in $(header source-files); do copy_tree_file "$here/../.." "$f" /source; done

# Kernel modules in dependency order.
modules_order="$stage/modules.order"
: > "$modules_order"
for m in $(header modules); do
  modprobe -S "$kver" --show-depends "$m" | awk '$1=="insmod"{print $2}' | while read -r ko; do
    grep -qx "$ko" "$modules_order" || { copy_file "$ko"; echo "$ko" >> "$modules_order"; }
  done
done

(cd "$stage" && find . -print0 | cpio --null -o -H newc --quiet) > "$out.tmp"
mv "$out.tmp" "$out"
du -sh "$out" | awk '{print "initramfs: " $1}'
