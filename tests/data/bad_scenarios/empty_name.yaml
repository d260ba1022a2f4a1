# expect: name: must not be empty
name: ''
net: c.net.xml
duration_s: 60
ego: {lane: 1}
