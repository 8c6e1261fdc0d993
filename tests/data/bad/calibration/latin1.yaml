# Calibración del laboratorio (Latin-1)
classes: {}
