game:
  half_s: 0x258
