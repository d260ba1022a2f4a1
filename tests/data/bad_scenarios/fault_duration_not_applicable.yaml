# expect: faults[0].duration_s: does not apply to kind sumo_error
name: t
net: c.net.xml
duration_s: 10
ego: {lane: 1}
faults:
  - {t_s: 5, kind: sumo_error, duration_s: 2}
