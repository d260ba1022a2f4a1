# expect: expectations.no_collision: expected a boolean (true or false), got the string "true"
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
expectations: {no_collision: "true"}
