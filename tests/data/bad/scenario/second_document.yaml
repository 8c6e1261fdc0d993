seed: 2
duration: 5
---
duration: 60
