# A net on which SUMO's own load fails an assertion and aborts (junction n2's tag broken: its request table
# no longer matches its logic): refused with exit 2, the process does not abort.
name: junction_abort_net
net: ../nets/junction_abort.net.xml
duration_s: 10
ego: {lane: 1}
