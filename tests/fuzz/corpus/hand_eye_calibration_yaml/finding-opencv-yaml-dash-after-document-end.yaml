%YAML:1.0
---
camera_in_flange:
   rows: 4
...
- x
