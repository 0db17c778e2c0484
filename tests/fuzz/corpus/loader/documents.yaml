---
name: t
---
name: u
