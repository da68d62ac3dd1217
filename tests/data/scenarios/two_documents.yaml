experiment: settle
---
experiment: settle
