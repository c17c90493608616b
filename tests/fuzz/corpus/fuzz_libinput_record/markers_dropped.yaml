# libinput record
version: 1
ndevices: 2
libinput:
  version: "1.22.1"
devices:
- node: /dev/input/event5
  evdev:
    name: "Mouse A"
    id: [3, 1133, 49271, 273]
    phys: "usb-0000:00:14.0-1/input0"
  hid: [
    0x05, 0x01
  ]
  udev:
    properties:
    - LIBINPUT_DEVICE_GROUP=3/46d/c077:usb-0000:00:14.0-1
    - MOUSE_DPI=400 *800 1600@1000
  events:
  # odomice: device_added at 0.000000
  - evdev:
    - [  0,   1000,   2,   0,      -3] # EV_REL / REL_X
    - [  0,   1000,   2,   1,       5] # EV_REL / REL_Y
    - [  0,   1000,   0,   0,       0] # SYN_REPORT
  - evdev:
    - [  0,   2000,   0,   3,       0] # SYN_DROPPED
    - [  0,   2000,   2,   0,       7]
    - [  0,   2000,   0,   0,       0]
  - evdev:
    - [  0,   3000,   2,   0,   32767]
    - [  0,   3000,   2,   1,  -32767]
    - [  0,   3000,   0,   0,       0]
    libinput:
    - [  0,   3000,   1, 272, 1]
  # odomice: device_removed at 0.004000
- node: /dev/input/event6
  evdev:
    name: "Mouse B"
    id: [3, 1133, 49271, 273]
  udev:
    properties:
    - LIBINPUT_DEVICE_GROUP=3/46d/c077:usb-0000:00:14.0-2
  events:
  - evdev:
    - [  0,   1500,   2,   1,       1]
    - [  0,   1500,   0,   0,       0]
  - evdev:
    - [  0,   2500,   2,   1,       2]
    - [  0,   2500,   0,   0,       0]
