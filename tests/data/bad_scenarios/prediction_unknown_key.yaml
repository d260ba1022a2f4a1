# expect: ego.driver.prediction.tau_s: unknown key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    prediction: {tau_s: 1}
