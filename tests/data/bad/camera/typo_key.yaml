top:
  exposure: 60
  exposre: 40
