# expect: ego.lane: expected an integer, got nothing
name: t
net: c.net.xml
duration_s: 60
ego:
  lane:
