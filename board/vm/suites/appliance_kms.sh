# The appliance's own visit on bochs-drm: guide-appliance with the VM board ([display]
# backend = "kms") and the VM's short visit (board/vm/visit.toml) on the simulated clock
# (--fast: the scripted visitor keeps its timing however slow TCG draws), then its report
# sent back for suites/appliance_kms_check.py. Two runs: "atomic" (the driver's default), the
# whole short visit with the connector forced off and back during it, and "legacy" (api
# forced), its first second (attract, greet). Voice and speech are off (the VM board has no
# audio devices). The second run finds the first one's shaders in Mesa's disk cache (/tmp):
# its first frame takes a quarter of the time.
# modules: bochs
# programs: guide-appliance
# data: /usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc
# build-files: data/map.blob data/motion.blob
# source-files: board/vm/board.toml board/vm/visit.toml
# host-check: appliance_kms_check.py
# expect: 4
i=0
while [ ! -e /dev/dri/card0 ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
echo "VM-UPTIME card0 $(cut -d' ' -f1 /proc/uptime)"
mount -t debugfs debugfs /sys/kernel/debug
export GALLIVM_PERF=nopt LP_NUM_THREADS=0 MESA_SHADER_CACHE_DIR=/tmp/mesa-shader-cache
connector=/sys/class/drm/card0-Virtual-1
uptime() { cut -d' ' -f1 /proc/uptime; }

# The connector forced off $1 s after the appliance's first framebuffer appears (its first
# modeset), and back $2 s later, each with the card's change uevent (bochs sends none).
hotplug() {
  until grep -q "allocated by = guide-applianc" /sys/kernel/debug/dri/0/framebuffer 2>/dev/null; do sleep 0.2; done
  echo "VM-UPTIME first-framebuffer $(uptime)"
  sleep "$1"
  echo off > $connector/status && echo change > /sys/class/drm/card0/uevent
  echo "VM-UPTIME unplugged $(uptime)"
  sleep "$2"
  echo detect > $connector/status && echo change > /sys/class/drm/card0/uevent
  echo "VM-UPTIME replugged $(uptime)"
}

visit() { # name board [guide-appliance options]
  name=$1 board=$2
  shift 2
  echo "VM-UPTIME $name-start $(uptime)"
  guide-appliance --board "$board" --content /build/data --scenario /source/board/vm/visit.toml --fast \
    --json "/tmp/$name.json" "$@"
  rc=$?
  echo "VM-UPTIME $name-done $(uptime)"
  if [ $rc -eq 0 ]; then echo "VMTEST appliance_${name}_exit PASS"; else echo "VMTEST appliance_${name}_exit FAIL rc=$rc"; fi
  [ -f "/tmp/$name.json" ] && vm-send-file "/tmp/$name.json" "$name.json"
}

hotplug 10 8 &
visit atomic /source/board/vm/board.toml
wait
sed 's/^api = "auto"/api = "legacy"/' /source/board/vm/board.toml > /tmp/legacy.toml
visit legacy /tmp/legacy.toml --seconds 1
