# expect: duraton_s: unknown key
name: t
net: c.net.xml
duraton_s: 60
ego: {lane: 1}
