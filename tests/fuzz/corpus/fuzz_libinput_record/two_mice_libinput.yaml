# libinput record
version: 1
ndevices: 2
libinput:
  version: "1.22.1"
  git: "unknown"
  autorestart: 2
system:
  os: "debian:12"
  kernel: "6.1.0-18-amd64"
  dmi: "dmi:bvnLENOVO:bvrN2IET93W(1.71):bd02/21/2022:svnLENOVO:pn20NYS3FV00:pvrThinkPadT490s:"
devices:
- node: /dev/input/event5
  evdev:
    # Name: Logitech USB Optical Mouse
    # ID: bus 0x0003 (usb) vendor 0x046d product 0xc077 version 0x0111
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
    #   Event code 11 (REL_WHEEL_HI_RES)
    # Event type 4 (EV_MSC)
    #   Event code 4 (MSC_SCAN)
    # Properties:
    name: "Logitech USB Optical Mouse"
    id: [3, 1133, 49271, 273]
    codes:
      0: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15] # EV_SYN
      1: [272, 273, 274] # EV_KEY
      2: [0, 1, 8, 11] # EV_REL
      4: [4] # EV_MSC
    properties: []
  hid: [
    0x05, 0x01, 0x09, 0x02, 0xa1, 0x01, 0x09, 0x01, 0xa1, 0x00, 0x05, 0x09, 0x19, 0x01, 0x29, 0x03,
    0x15, 0x00, 0x25, 0x01, 0x95, 0x03, 0x75, 0x01, 0x81, 0x02, 0xc0, 0xc0
  ]
  udev:
    properties:
    - ID_INPUT=1
    - ID_INPUT_MOUSE=1
    - LIBINPUT_DEVICE_GROUP=3/46d/c077:usb-0000:00:14.0-1
    - MOUSE_DPI=1000@125
  quirks:
  - AttrPointingStickIntegration=external
  libinput:
    capabilities: [pointer]
  future_key: {something: [1, 2, 3]}
  events:
  # Current time is 14:03:27
  - evdev:
    - [  0,      0,   2,   0,       2] # EV_REL / REL_X                     2
    - [  0,      0,   2,   1,      -1] # EV_REL / REL_Y                    -1
    - [  0,      0,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +0ms
  - libinput:
    - {time: 0.000000, type: POINTER_MOTION, delta: [  2.00,  -1.00], unaccel: [  2.00,  -1.00]}
  - evdev:
    - [  0,   8012,   2,   0,       3] # EV_REL / REL_X                     3
    - [  0,   8012,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
    libinput:
    - {time: 0.008012, type: POINTER_MOTION, delta: [  3.00,   0.00], unaccel: [  3.00,   0.00]}
  - hid:
      time: [  0,   8100]
      hidraw0: [
        0x00, 0x03, 0x00, 0x00
      ]
  - evdev:
    - [  0,  16020,   4,   4,  589825] # EV_MSC / MSC_SCAN             589825
    - [  0,  16020,   1, 272,       1] # EV_KEY / BTN_LEFT                  1
    - [  0,  16020,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  0,  24031,   2,   0,      -5] # EV_REL / REL_X                    -5
    - [  0,  24031,   2,   1,       4] # EV_REL / REL_Y                     4
    - [  0,  24031,   2,   8,       1] # EV_REL / REL_WHEEL                 1
    - [  0,  24031,   2,  11,     120] # EV_REL / REL_WHEEL_HI_RES        120
    - [  0,  24031,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  0,  32040,   2,   8,      -1] # EV_REL / REL_WHEEL                -1
    - [  0,  32040,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  0,  40050,   0,   3,       0] # ------------ SYN_DROPPED (0) ---------- +8ms
  # after SYN_DROPPED the kernel's events up to the next SYN_REPORT are stale: REL_X 7 is discarded
  - evdev:
    - [  0,  48061,   2,   0,       7] # EV_REL / REL_X                     7
    - [  0,  48061,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
  - evdev:
    - [  1,   2000,   2,   1,      10] # EV_REL / REL_Y                    10
    - [  1,   2000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +954ms
  # Current time is 14:03:28
  - evdev:
    - [  1,  10000,   2,   0,       1] # EV_REL / REL_X                     1
    - [  1,  10000,   2,   1,       1] # EV_REL / REL_Y                     1
    - [  1,  10000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +8ms
- node: /dev/input/event7
  evdev:
    # Name: PixArt USB Optical Mouse
    # ID: bus 0x0003 (usb) vendor 0x093a product 0x2510 version 0x0111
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
    # Event type 4 (EV_MSC)
    #   Event code 4 (MSC_SCAN)
    # Properties:
    name: "PixArt USB Optical Mouse"
    id: [3, 2362, 9488, 273]
    codes:
      0: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15] # EV_SYN
      1: [272, 273, 274] # EV_KEY
      2: [0, 1, 8] # EV_REL
      4: [4] # EV_MSC
    properties: []
  udev:
    properties:
    - ID_INPUT=1
    - ID_INPUT_MOUSE=1
    - LIBINPUT_DEVICE_GROUP=3/93a/2510:usb-0000:00:14.0-2
    - MOUSE_DPI=400 *800 1600@1000
  quirks:
  events:
  - libinput:
    - {type: DEVICE_ADDED, seat: seat0, logical_seat: default}
  - evdev:
    - [  0,   4000,   2,   0,       1] # EV_REL / REL_X                     1
    - [  0,   4000,   2,   1,       1] # EV_REL / REL_Y                     1
    - [  0,   4000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +4ms
  - evdev:
    - [  0,   8012,   2,   0,      -2] # EV_REL / REL_X                    -2
    - [  0,   8012,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +4ms
  - evdev:
    - [  0,  12000,   2,   1,      -3] # EV_REL / REL_Y                    -3
    - [  0,  12000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +4ms
  - evdev:
    - [  0, 500000,   2,   0,       4] # EV_REL / REL_X                     4
    - [  0, 500000,   2,   1,       4] # EV_REL / REL_Y                     4
    - [  0, 500000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +488ms
  - evdev:
    - [  1,   6000,   2,   0,      10] # EV_REL / REL_X                    10
    - [  1,   6000,   2,   1,     -10] # EV_REL / REL_Y                   -10
    - [  1,   6000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +506ms
