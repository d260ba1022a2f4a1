# expect: faults[0].duration_s: required
name: t
net: c.net.xml
duration_s: 10
ego: {lane: 1}
faults:
  - {t_s: 2, kind: planner_silent}
