#!/usr/bin/env bash
# kernel.sh version|image: the installed Debian kernel (linux-image-amd64) the VM boots.
set -euo pipefail
image=$(ls -1 /boot/vmlinuz-*-amd64 2>/dev/null | sort -V | tail -1 || true)
[ -n "$image" ] && [ -r "$image" ] || { echo "no readable /boot/vmlinuz-*-amd64 (install linux-image-amd64)" >&2; exit 1; }
case "${1:-image}" in
  version) basename "$image" | sed 's/^vmlinuz-//' ;;
  image) echo "$image" ;;
esac
