# expect: faults[0].t_s: must be <= duration_s (10)
name: t
net: c.net.xml
duration_s: 10
ego: {lane: 1}
faults:
  - {t_s: 12, kind: remove_ego}
