# expect: duration_s: must be finite
name: t
net: c.net.xml
duration_s: .nan
ego: {lane: 1}
