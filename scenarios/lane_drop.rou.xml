<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand on sumo_nets/lane_drop.net.xml: 1 600 veh/h over three lanes, cars and trucks, driven by SUMO's own
     models; the right lane's vehicles change left before it ends. -->
<routes>
  <vTypeDistribution id="mix">
    <vType id="passenger" length="4.5" width="1.8" maxSpeed="20" accel="2.6" decel="4.5" sigma="0.5" speedFactor="0.85" speedDev="0.1" probability="0.9"/>
    <vType id="truck" vClass="truck" length="12" width="2.5" maxSpeed="15" accel="1.3" decel="4.0" sigma="0.5" probability="0.1"/>
  </vTypeDistribution>
  <flow id="traffic" type="mix" from="three" to="two" begin="0" end="3600" vehsPerHour="1600" departLane="random" departSpeed="desired"/>
</routes>
