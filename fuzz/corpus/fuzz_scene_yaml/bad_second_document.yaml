# expect-contains: expected one YAML document, got 2 documents (separated by '---')
name: x
---
name: y
