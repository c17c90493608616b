# libinput record
version: 1
ndevices: 0
libinput:
  version: "1.22.1"
  git: "unknown"
  autorestart: 2
system:
  os: "debian:12"ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ
  kernel: "6.1.0-18kIntegr libinput record
# w'phys')
version: 1
ndeviceritten by odomice (ls: