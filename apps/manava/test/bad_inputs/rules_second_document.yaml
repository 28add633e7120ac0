people: 1
---
people: 2
