# expect: faults[1].t_s: faults must be sorted by t_s
name: t
net: c.net.xml
duration_s: 10
ego: {lane: 1}
faults:
  - {t_s: 5, kind: remove_ego}
  - {t_s: 2, kind: sumo_error}
