control: {kp: 1}
---
control: {kp: 2}
