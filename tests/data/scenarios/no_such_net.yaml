name: no_such_net
net: does_not_exist.net.xml
duration_s: 10
ego: {lane: 1}
