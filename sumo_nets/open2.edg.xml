<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="in" from="a" to="b" numLanes="2" width="3.5" speed="20.0" spreadType="center" shape="0.000,0.000 300.000,0.000"/>
    <edge id="curve" from="b" to="c" numLanes="2" width="3.5" speed="20.0" spreadType="center" shape="300.000,0.000 313.084,0.343 326.132,1.370 339.109,3.078 351.978,5.463 364.705,8.519 377.254,12.236 389.592,16.605 401.684,21.614 413.498,27.248 425.000,33.494 436.160,40.332 446.946,47.746 457.330,55.714 467.283,64.214 476.777,73.223"/>
    <edge id="out" from="c" to="d" numLanes="2" width="3.5" speed="20.0" spreadType="center" shape="476.777,73.223 688.909,285.355"/>
</edges>
