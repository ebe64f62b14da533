#!/bin/sh
# Boots Debian's kernel (linux-image-amd64) under qemu-system-x86_64 in software emulation with a
# small initramfs (busybox-static, the kernel's can, can-raw, can-dev and vcan modules, the test program and
# its shared libraries), creates vcan0 (classic) and vcan1 (CAN FD) and runs the test program on a
# real Linux CAN stack. Exit 0 only when every run in the guest printed "E2E PASS".
# With CLI (the cograsp program) also runs `cograsp can-sim` on vcan2 and the program's master
# against it, two processes paced in real time.
#   run_can_vm.sh PROGRAM WORKDIR [CLI]
set -eu
program=$1
work=$2
cli=${3:-}
kernel=$(ls /boot/vmlinuz-* 2>/dev/null | sort -V | tail -n 1)
[ -n "$kernel" ] || { echo "run_can_vm: no /boot/vmlinuz-* (install linux-image-amd64)" >&2; exit 2; }
version=${kernel#/boot/vmlinuz-}
modules=/lib/modules/$version/kernel
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
  [ -f "$modules/$m" ] || { echo "run_can_vm: $modules/$m missing" >&2; exit 2; }
done

root=$work/initramfs
rm -rf "$root"
mkdir -p "$root/bin" "$root/proc" "$root/sys" "$root/dev" "$root/modules"
cp /bin/busybox "$root/bin/busybox"
for a in sh mount insmod ip poweroff echo cat; do ln -s busybox "$root/bin/$a"; done
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do cp "$modules/$m" "$root/modules/"; done
cp "$program" "$root/bin/can_e2e"
[ -z "$cli" ] || cp "$cli" "$root/bin/cograsp"
# The programs' shared libraries and loader, at their own paths.
for p in "$program" $cli; do
  ldd "$p" | awk '/=> \// {print $3} /^[[:space:]]*\/lib/ {print $1}'
done | sort -u | while read -r lib; do
  mkdir -p "$root$(dirname "$lib")"
  cp "$lib" "$root$lib"
done
cat > "$root/init" <<'INIT'
#!/bin/sh
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
insmod /modules/can.ko && insmod /modules/can-raw.ko && insmod /modules/can-dev.ko && insmod /modules/vcan.ko
ip link add dev vcan0 type vcan && ip link set vcan0 up
ip link add dev vcan1 type vcan && ip link set vcan1 mtu 72 && ip link set vcan1 up
echo "guest: CAN up"
/bin/can_e2e
if [ -x /bin/cograsp ]; then
  ip link add dev vcan2 type vcan && ip link set vcan2 up
  /bin/cograsp can-sim --interface vcan2 --drives 11,12 --ft 21 --duration 60 &
  /bin/can_e2e vcan2
  kill %1 2>/dev/null
fi
echo "guest: done"
poweroff -f
INIT
chmod +x "$root/init"
(cd "$root" && find . | busybox cpio -o -H newc 2>/dev/null | gzip -1) > "$work/initramfs.cpio.gz"

start=$(date +%s.%N)
timeout 170 qemu-system-x86_64 -accel tcg -m 512 -smp 1 -nographic -no-reboot -kernel "$kernel" \
  -initrd "$work/initramfs.cpio.gz" -append "console=ttyS0 panic=-1 quiet loglevel=3" > "$work/console.log" 2>&1 || true
end=$(date +%s.%N)
cat "$work/console.log" | tr -d '\r' | grep -E "^(PASS|FAIL|E2E|guest:)" || true
boot=$(tr -d '\r' < "$work/console.log" | grep -c "guest: CAN up" || true)
echo "run_can_vm: qemu ran $(echo "$end - $start" | bc) s"
expected=1
[ -z "$cli" ] || expected=2
passes=$(tr -d '\r' < "$work/console.log" | grep -c "^E2E PASS" || true)
if grep -q "E2E FAIL" "$work/console.log" || [ "$passes" -ne "$expected" ]; then
  echo "run_can_vm: the guest did not pass ($passes of $expected runs); its console:" >&2
  tr -d '\r' < "$work/console.log" >&2
  exit 1
fi
[ "$boot" -ge 1 ]
