# hal/v4l2 on the kernel's own vivid driver: Y16 at 640x480 by mmap streaming through the real
# ioctls (tests/integration/v4l2/vivid_capture_test.cpp), frames in order with monotonic
# stamps, the sequence gaps of the slow emulated CPU counted, the tracker run on every frame.
# vivid offers no Z16; Y16 has the same layout. n_devs=1 makes one capture node.
# modules: vivid
# programs: v4l2_vivid_test
# expect: 1
i=0
while ! ls /dev/video* > /dev/null 2>&1 && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
echo "VM-UPTIME video $(cut -d' ' -f1 /proc/uptime)"
if v4l2_vivid_test --gtest_brief=1; then
  echo "VMTEST v4l2_vivid PASS"
else
  echo "VMTEST v4l2_vivid FAIL"
fi
