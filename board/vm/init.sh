#!/bin/busybox sh
# /init of the test VM: mount the kernel file systems, load the suite's modules, run
# /suite.sh with its output on the serial console, then power off. Lines the host reads:
#   VMTEST <name> PASS|FAIL ...   one per check, from the suite's programs
#   VM-UPTIME <event> <seconds>   guest time since the kernel started
#   VM-DONE rc=<status>           the suite finished
#   VMFILE <name>|<line>          a guest file sent back (vm-send-file FILE NAME in a suite)
/bin/busybox --install -s /usr/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mount -t tmpfs tmpfs /tmp
echo "VM-UPTIME init $(cut -d' ' -f1 /proc/uptime)"
while read -r ko; do insmod "$ko" || echo "init: insmod $ko failed"; done < /modules.order
export LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu HOME=/tmp XDG_RUNTIME_DIR=/tmp
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
echo "VM-UPTIME modules $(cut -d' ' -f1 /proc/uptime)"
printf '#!/bin/busybox sh\nsed "s/^/VMFILE $2|/" "$1"\n' > /usr/bin/vm-send-file
chmod 755 /usr/bin/vm-send-file
sh /suite.sh
echo "VM-DONE rc=$?"
sync
poweroff -f
