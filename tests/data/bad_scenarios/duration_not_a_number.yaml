# expect: duration_s: expected a number, got "abc"
name: t
net: c.net.xml
duration_s: abc
ego: {lane: 1}
