classes:
  orange:
    radius: 0x8
