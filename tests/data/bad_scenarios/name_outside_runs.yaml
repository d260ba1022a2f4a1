# expect: name: may contain only letters, digits, '_', '.' and '-', as it names the run directory (got "../../x")
name: ../../x
net: c.net.xml
duration_s: 60
ego: {lane: 1}
