# expect: duration_s<U+200B>: unknown key (allowed: name, net
name: t
net: c.net.xml
duration_s​: 60
ego: {lane: 1}
