# expect: expected one YAML document, got more than one
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
---
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
