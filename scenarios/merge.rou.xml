<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand on sumo_nets/merge.net.xml: 1 200 veh/h on the main road and 400 veh/h from the on-ramp, cars and
     trucks, driven by SUMO's own models. -->
<routes>
  <vTypeDistribution id="mix">
    <vType id="passenger" length="4.5" width="1.8" maxSpeed="20" accel="2.6" decel="4.5" sigma="0.5" speedFactor="0.85" speedDev="0.1" probability="0.9"/>
    <vType id="truck" vClass="truck" length="12" width="2.5" maxSpeed="15" accel="1.3" decel="4.0" sigma="0.5" probability="0.1"/>
  </vTypeDistribution>
  <flow id="main" type="mix" from="in" to="out" begin="0" end="3600" vehsPerHour="1200" departLane="random" departSpeed="desired"/>
  <flow id="onramp" type="mix" from="ramp" to="out" begin="0" end="3600" vehsPerHour="400" departLane="0" departSpeed="desired"/>
</routes>
