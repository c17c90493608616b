# Device tests (label device), umockdev.
