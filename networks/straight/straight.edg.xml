<?xml version="1.0" encoding="UTF-8"?>
<!-- Each direction: lane 0 a 4.0 m sidewalk, lane 1 a 4.0 m driving lane, 50 km/h. -->
<edges>
    <edge id="WX" from="W" to="X" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="XE" from="X" to="E" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="EX" from="E" to="X" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="XW" from="X" to="W" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
</edges>
