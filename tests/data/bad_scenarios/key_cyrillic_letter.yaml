# expect: ego.vehicle.len<U+043E>gth_m: unknown key (allowed: length_m, width_m
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle:
    lenоgth_m: 5
