# expect: duration_s: the run's planning work, particles x budget.calls x horizon steps x cycles (duration_s / exec_s) = 10000 x 100 x 17 x 144000 = 2448000000000 particle-steps, must be <= 36000000000 (about 3 hours): shorten the run or lower the work of a cycle
name: t
net: c.net.xml
duration_s: 86400
ego:
  lane: 1
  driver:
    pf: {particles: 10000, budget: {calls: 100}}
