#!/bin/sh
# Boots Debian's kernel (linux-image-amd64) under qemu-system-x86_64 in software emulation with a
# small initramfs (busybox-static, the kernel's can, can-raw, can-dev and vcan modules, the test program and
# its shared libraries), creates vcan0 (classic) and vcan1 (CAN FD) and runs the test program on a
# real Linux CAN stack. Exit 0 only when every run in the guest printed "E2E PASS".
# With CLI (the cograsp program) also runs `cograsp can-sim` on vcan2 and the program's master
# against it, two processes paced in real time; and `cograsp bus up` (examples/bus/sim_bus.yml)
# against strict simulated drives and an F/T sensor on vcan3, whose candump -L log can-utils'
# canplayer then replays onto vcan4, where candump must see the same frames.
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
for a in sh mount insmod ip poweroff echo cat sleep kill awk cmp wc grep; do ln -s busybox "$root/bin/$a"; done
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do cp "$modules/$m" "$root/modules/"; done
cp "$program" "$root/bin/can_e2e"
[ -z "$cli" ] || cp "$cli" "$root/bin/cograsp"
examples=$(cd "$(dirname "$0")/../../examples/bus" && pwd)
mkdir -p "$root/bus" && cp "$examples/sim_bus.yml" "$examples/cograsp_sim_drive.eds" "$root/bus/"
canutils=""
for t in candump canplayer; do
  if command -v $t >/dev/null; then cp "$(command -v $t)" "$root/bin/$t"; canutils="$canutils $(command -v $t)"; fi
done
# The programs' shared libraries and loader, at their own paths.
for p in "$program" $cli $canutils; do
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
  ip link add dev vcan3 type vcan && ip link set vcan3 up
  ip link add dev vcan4 type vcan && ip link set vcan4 up
  /bin/cograsp can-sim --interface vcan3 --drives 1,2,3,4,5,6 --ft 20 --cycle-us 1000 --duration 60 &
  sim=$!
  if /bin/cograsp bus up /bus/sim_bus.yml --interface vcan3 --enable --duration 1 --log /bus.log; then
    echo "BUS UP PASS"
  else
    echo "BUS UP FAIL"
  fi
  # Ctrl-C while holding: quick stop, NMT stop, exit 0.
  /bin/cograsp bus up /bus/sim_bus.yml --interface vcan3 --enable > /up.txt 2>&1 &
  up=$!
  for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do
    grep -q holding /up.txt && break
    sleep 1
  done
  kill -INT $up
  wait $up && grep -q "quick stop, NMT stop (interrupted)" /up.txt && grep -q holding /up.txt \
    && echo "BUS STOP PASS" || { echo "BUS STOP FAIL"; cat /up.txt; }
  kill $sim 2>/dev/null
  if [ -x /bin/canplayer ]; then
    /bin/candump -L vcan4 > /replay.log &
    dump=$!
    sleep 1
    /bin/canplayer -I /bus.log vcan4=vcan3
    sleep 1
    kill $dump 2>/dev/null
    wait $dump 2>/dev/null
    awk '{print $3}' /bus.log > /sent.txt
    awk '{print $3}' /replay.log > /seen.txt
    echo "guest: bus.log $(wc -l < /sent.txt) frames, replayed $(wc -l < /seen.txt)"
    if cmp -s /sent.txt /seen.txt; then echo "BUS REPLAY PASS"; else echo "BUS REPLAY FAIL"; fi
  fi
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
cat "$work/console.log" | tr -d '\r' | grep -E "^(PASS|FAIL|E2E|BUS|guest:|bus:|cograsp)" || true
boot=$(tr -d '\r' < "$work/console.log" | grep -c "guest: CAN up" || true)
echo "run_can_vm: qemu ran $(echo "$end - $start" | bc) s"
expected=1
[ -z "$cli" ] || expected=2
passes=$(tr -d '\r' < "$work/console.log" | grep -c "^E2E PASS" || true)
bus_ok=1
if [ -n "$cli" ]; then
  grep -q "^BUS UP PASS" "$work/console.log" || bus_ok=0
  grep -q "^BUS STOP PASS" "$work/console.log" || bus_ok=0
  if command -v canplayer >/dev/null; then grep -q "^BUS REPLAY PASS" "$work/console.log" || bus_ok=0; fi
fi
if grep -q "E2E FAIL" "$work/console.log" || [ "$passes" -ne "$expected" ] || [ "$bus_ok" -ne 1 ]; then
  echo "run_can_vm: the guest did not pass ($passes of $expected runs); its console:" >&2
  tr -d '\r' < "$work/console.log" >&2
  exit 1
fi
[ "$boot" -ge 1 ]
