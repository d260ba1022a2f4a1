# expect: ego.driver.prediction.growth_mps: must be >= 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    prediction: {growth_mps: -0.1}
