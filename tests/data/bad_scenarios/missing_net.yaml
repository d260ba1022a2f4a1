# expect: net: required key is missing
name: t
duration_s: 60
ego: {lane: 1}
