# The harness alone: the kernel boots, /init runs, the VM powers off. The floor of every
# suite's time (kernel + a busybox-only initramfs under TCG).
# modules:
# programs:
# data:
# expect: 1
echo "VMTEST boot PASS uptime_s=$(cut -d' ' -f1 /proc/uptime)"
