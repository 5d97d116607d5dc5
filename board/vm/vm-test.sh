#!/usr/bin/env bash
# vm-test.sh --build-dir DIR [--suite NAME] [--timeout S]
# Boots Debian's own kernel (linux-image-amd64) under qemu-system-x86_64 with TCG (no KVM)
# and an initramfs made from the suite (suites/NAME.sh: its programs from DIR/bin, their
# libraries, Mesa, its data and kernel modules), then reads the serial console: every
# "VMTEST <name> PASS|FAIL" line is a check; the run passes when the suite's "# expect: N"
# checks all passed and the guest finished. Log and initramfs in DIR/vm/.
# Files come back on the console too: each line of a guest file is printed as
# "VMFILE <name>|<line>" (vm-send-file, made by init.sh) and written to DIR/vm/SUITE.out/<name>; a
# suite's "# host-check: SCRIPT" (in suites/) then runs on the host with that folder and the
# log, and its own "VMTEST <name> PASS|FAIL" lines count with the guest's.
# Exit 77 (CTest: skipped) only where qemu, the kernel image or the initramfs tools are missing.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build_dir= suite=display_kms timeout_s=600
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    --suite) suite=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    *) echo "vm-test: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -n "$build_dir" ] || { echo "vm-test: --build-dir is required" >&2; exit 2; }
build_dir=$(cd "$build_dir" && pwd)
suite_file="$here/suites/$suite.sh"
[ -f "$suite_file" ] || { echo "vm-test: no suite $suite_file" >&2; exit 2; }

skip() { echo "vm-test: SKIPPED: $*"; exit 77; }
command -v qemu-system-x86_64 >/dev/null || skip "qemu-system-x86_64 is not installed (package qemu-system-x86)"
[ -x /bin/busybox ] || skip "/bin/busybox is missing (package busybox-static)"
command -v cpio >/dev/null || skip "cpio is not installed"
command -v modprobe >/dev/null || skip "modprobe is not installed (package kmod)"
kernel=$("$here/kernel.sh" image) || skip "no kernel image (package linux-image-amd64)"
for p in $(sed -n 's/^# programs: *//p' "$suite_file"); do
  [ -x "$build_dir/bin/$p" ] || { echo "vm-test: $build_dir/bin/$p is not built" >&2; exit 1; }
done

mkdir -p "$build_dir/vm"
initrd="$build_dir/vm/$suite.cpio" log="$build_dir/vm/$suite.log"
t0=$(date +%s.%N)
"$here/make-initramfs.sh" "$initrd" "$suite_file" "$build_dir/bin"
t1=$(date +%s.%N)
echo "vm-test: booting $kernel (TCG) with $initrd; console in $log"
set +e
timeout "$timeout_s" qemu-system-x86_64 -machine q35 -accel tcg -cpu max -smp 2 -m 2048 \
  -display none -serial stdio -monitor none -no-reboot -nodefaults -device VGA \
  -kernel "$kernel" -initrd "$initrd" \
  -append "console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init" > "$log" 2>&1
qemu_rc=$?
set -e
t2=$(date +%s.%N)
tr -d '\r' < "$log" | grep -E '^(VMTEST|VM-|vm-check|init:|guide-appliance)|^ *(/dev/dri|  [A-Z])' || true
out_dir="$build_dir/vm/$suite.out"
rm -rf "$out_dir"
mkdir -p "$out_dir"
tr -d '\r' < "$log" | awk -v dir="$out_dir" '
  /^VMFILE [A-Za-z0-9._-]+\|/ { i = index($0, "|"); name = substr($0, 8, i - 8)
                                print substr($0, i + 1) > (dir "/" name) }'
checks="$log"
host_check=$(sed -n 's/^# host-check: *//p' "$suite_file")
if [ -n "$host_check" ]; then
  checks="$build_dir/vm/$suite.checks"
  { tr -d '\r' < "$log"; python3 "$here/suites/$host_check" "$out_dir" "$log" 2>&1; } > "$checks" || true
  grep -E '^(VMTEST|host-check)' "$checks" | grep -v -x -F -f <(tr -d '\r' < "$log") || true
fi
expect=$(sed -n 's/^# expect: *//p' "$suite_file")
passed=$(tr -d '\r' < "$checks" | grep -c "^VMTEST [^ ]* PASS" || true)
failed=$(tr -d '\r' < "$checks" | grep -c "^VMTEST [^ ]* FAIL" || true)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v rc="$qemu_rc" -v p="$passed" -v f="$failed" -v e="$expect" \
  'BEGIN { printf "vm-test: initramfs %.1f s, qemu %.1f s (exit %d); %d passed, %d failed, %s expected\n", b - a, c - b, rc, p, f, e }'
if [ "$qemu_rc" -eq 124 ]; then echo "vm-test: FAIL: the VM ran past ${timeout_s}s"; tail -20 "$log"; exit 1; fi
grep -q "VM-DONE" "$log" || { echo "vm-test: FAIL: the guest never finished its suite"; tail -30 "$log"; exit 1; }
[ "$failed" -eq 0 ] && [ "$passed" -eq "$expect" ] || { echo "vm-test: FAIL"; exit 1; }
echo "vm-test: PASS"
