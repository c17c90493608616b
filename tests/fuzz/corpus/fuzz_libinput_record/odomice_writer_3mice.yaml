# libinput record
# written by odomice (libinput-record format, plus evdev 'phys')
version: 1
ndevices: 3
libinput:
  version: "unknown"
  git: "unknown"
system:
  os: "debian:12"
  kernel: "6.18.44-fc-v1607"
  dmi: "unknown"
devices:
- node: /dev/input/sim-1
  evdev:
    # Name: odomice simulated mouse 1
    # ID: bus 0x0006 vendor 0x0000 product 0x0000 version 0x0000
    # Supported Events:
    # Event type 0 (EV_SYN)
    # Event type 1 (EV_KEY)
    #   Event code 272 (BTN_LEFT)
    #   Event code 273 (BTN_RIGHT)
    #   Event code 274 (BTN_MIDDLE)
    # Event type 2 (EV_REL)
    #   Event code 0 (REL_X)
    #   Event code 1 (REL_Y)
    #   Event code 8 (REL_WHEEL)
    # Properties:
    name: "odomice simulated mouse 1"
    id: [6, 0, 0, 0]
    codes:
      0: [0, 1, 2, 3] # EV_SYN
      1: [272, 273, 274] # EV_KEY
      2: [0, 1, 8] # EV_REL
    properties: []
    phys: "sim-1/input0"
  udev:
    properties:
    - ID_INPUT=1
    - ID_INPUT_MOUSE=1
    - LIBINPUT_DEVICE_GROUP=6/0/0:sim-1
    - MOUSE_DPI=1631
  events:
  - evdev:
    - [  1, 212260,   2,   1,       1] # EV_REL / REL_Y                     1
    - [  1, 212260,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +1212ms
  - evdev:
    - [  1, 220260,   2,   1,       2] # EV_REL / REL_Y                     2
    - [  1, 220260,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1, 228260,   2,   1,       3] # EV_REL / REL_Y                     3
    - [  1, 228260,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1, 236260,   2,   1,       5] # EV_REL / REL_Y                     5
    - [  1, 236260,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
- node: /dev/input/sim-2
  evdev:
    # Name: odomice simulated mouse 2
    # ID: bus 0x0006 vendor 0x0000 product 0x0000 version 0x0000
    # Supported Events:
    # Event type 0 (EV_SYN)
    # Event type 1 (EV_KEY)
    #   Event code 272 (BTN_LEFT)
    #   Event code 273 (BTN_RIGHT)
    #   Event code 274 (BTN_MIDDLE)
    # Event type 2 (EV_REL)
    #   Event code 0 (REL_X)
    #   Event code 1 (REL_Y)
    #   Event code 8 (REL_WHEEL)
    # Properties:
    name: "odomice simulated mouse 2"
    id: [6, 0, 0, 0]
    codes:
      0: [0, 1, 2, 3] # EV_SYN
      1: [272, 273, 274] # EV_KEY
      2: [0, 1, 8] # EV_REL
    properties: []
    phys: "sim-2/input0"
  udev:
    properties:
    - ID_INPUT=1
    - ID_INPUT_MOUSE=1
    - LIBINPUT_DEVICE_GROUP=6/0/0:sim-2
    - MOUSE_DPI=1684
  events:
  - evdev:
    - [  1, 213519,   2,   1,       2] # EV_REL / REL_Y                     2
    - [  1, 213519,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +1213ms
  - evdev:
    - [  1, 221519,   2,   1,       2] # EV_REL / REL_Y                     2
    - [  1, 221519,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1, 229519,   2,   1,       3] # EV_REL / REL_Y                     3
    - [  1, 229519,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1, 237519,   2,   1,       5] # EV_REL / REL_Y                     5
    - [  1, 237519,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
- node: /dev/input/sim-3
  evdev:
    # Name: odomice simulated mouse 3
    # ID: bus 0x0006 vendor 0x0000 product 0x0000 version 0x0000
    # Supported Events:
    # Event type 0 (EV_SYN)
    # Event type 1 (EV_KEY)
    #   Event code 272 (BTN_LEFT)
    #   Event code 273 (BTN_RIGHT)
    #   Event code 274 (BTN_MIDDLE)
    # Event type 2 (EV_REL)
    #   Event code 0 (REL_X)
    #   Event code 1 (REL_Y)
    #   Event code 8 (REL_WHEEL)
    # Properties:
    name: "odomice simulated mouse 3"
    id: [6, 0, 0, 0]
    codes:
      0: [0, 1, 2, 3] # EV_SYN
      1: [272, 273, 274] # EV_KEY
      2: [0, 1, 8] # EV_REL
    properties: []
    phys: "sim-3/input0"
  udev:
    properties:
    - ID_INPUT=1
    - ID_INPUT_MOUSE=1
    - LIBINPUT_DEVICE_GROUP=6/0/0:sim-3
    - MOUSE_DPI=1732
  events:
  - evdev:
    - [  1, 213297,   2,   1,       2] # EV_REL / REL_Y                     2
    - [  1, 213297,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +1213ms
  - evdev:
    - [  1, 221297,   2,   1,       2] # EV_REL / REL_Y                     2
    - [  1, 221297,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1, 229297,   2,   1,       3] # EV_REL / REL_Y                     3
    - [  1, 229297,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1, 237297,   2,   1,       5] # EV_REL / REL_Y                     5
    - [  1, 237297,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms