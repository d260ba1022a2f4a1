# expect: ego.driver.pf.max_tree_nodes: must be >= 10
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {max_tree_nodes: 5}
