<?xml version="1.0" encoding="UTF-8"?>
<!-- A route through an edge that sumo_nets/circuit2.net.xml does not have. -->
<routes>
  <route id="lost" edges="top nowhere"/>
  <vehicle id="v0" route="lost" depart="0"/>
</routes>
