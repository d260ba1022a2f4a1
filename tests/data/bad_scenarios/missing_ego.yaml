# expect: ego: required key is missing
name: t
net: c.net.xml
duration_s: 60
