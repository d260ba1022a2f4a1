# expect: :4:6: invalid YAML: illegal map value
name: t
net: c.net.xml
  ego: 1
