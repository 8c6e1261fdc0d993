# Camera settings, per camera (platform/camera_settings.hpp: keys, units, ranges of the Nao's
# MT9M114). Load at start with `activa sim --camera-settings FILE` or a scenario's
# `camera_settings:`; check with `activa check FILE`. These are the defaults: a neutral camera,
# under which the simulator's image is what it renders. Every key may be left out.
top:
  brightness: 55       # 0..255, luminance offset (55 adds nothing)
  contrast: 32         # 16..64, slope around mid-grey (32: 1)
  saturation: 128      # 0..255, chroma scale (128: as is)
  hue: 0               # -180..180 degrees
  exposure: 100        # 1..2500 tenths of a millisecond
  gain: 32             # 32..255 (32: 1x)
  white_balance: 5000  # 2700..6500 Kelvin
  auto_exposure: false
  auto_white_balance: false
bottom:
  exposure: 100
  gain: 32
