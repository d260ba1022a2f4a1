# expect: :4:11: invalid YAML: end of sequence flow not found
name: t
route: [bottom, east
duration_s: 60
