name: corrupt_net
net: ../nets/corrupt.net.xml
duration_s: 10
ego: {lane: 1}
