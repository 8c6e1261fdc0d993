duration: 10
game:
  half_s: 300
  events:
    - {t: 5, penalise: {penalty: pushing, sec: 30}}
