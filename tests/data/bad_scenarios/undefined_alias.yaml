# expect: invalid YAML: the referenced anchor is not defined
name: t
net: c.net.xml
duration_s: 60
ego: *missing
