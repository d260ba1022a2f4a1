# expect: ego.speed: unknown key
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1, speed: 12}
