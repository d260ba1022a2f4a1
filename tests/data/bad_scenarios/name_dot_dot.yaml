# expect: name: must not be "." or "..", as it names the run directory
name: ..
net: c.net.xml
duration_s: 60
ego: {lane: 1}
