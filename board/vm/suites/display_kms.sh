# The KMS display backend on bochs-drm (qemu -device VGA), each run against the offscreen
# backend's frame of the same content: atomic with a hotplug and a stolen DRM master, legacy
# with a hotplug, and a projector rotated 90 and mirrored. 640x480 and few frames, because
# llvmpipe under TCG takes 1-2 s a frame and ~20 s to compile the first frame's shaders;
# GALLIVM_PERF=nopt skips LLVM's optimisation passes (first frame 22 s instead of 33 s).
# modules: bochs
# programs: kms_vm_check
# data: /usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc
# expect: 3
i=0
while [ ! -e /dev/dri/card0 ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
echo "VM-UPTIME card0 $(cut -d' ' -f1 /proc/uptime)"
kms_vm_check --list-outputs
export GALLIVM_PERF=nopt LP_NUM_THREADS=0
rc=0
kms_vm_check --name atomic --api atomic --mode 640x480 --frames 18 --capture 3 \
  --unplug-at 5 --unplug-frames 3 --steal-master-at 10 --steal-frames 2 || rc=1
echo "VM-UPTIME atomic-done $(cut -d' ' -f1 /proc/uptime)"
kms_vm_check --name legacy --api legacy --mode 640x480 --frames 10 --capture 3 \
  --unplug-at 5 --unplug-frames 2 || rc=1
echo "VM-UPTIME legacy-done $(cut -d' ' -f1 /proc/uptime)"
kms_vm_check --name rotated --mode 640x480 --rotation 90 --mirror --frames 6 --capture 2 || rc=1
exit $rc
