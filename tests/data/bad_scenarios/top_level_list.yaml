# expect: expected a map at the top level
- name: t
- net: c.net.xml
