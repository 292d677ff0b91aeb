<?xml version="1.0" encoding="UTF-8"?>
<!-- Each direction: lane 0 a 4.0 m sidewalk, lane 1 a 4.0 m driving lane, 50 km/h; the cross road has priority. -->
<edges>
    <edge id="WX" from="W" to="X" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="XW" from="X" to="W" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="XJ" from="X" to="J" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="JX" from="J" to="X" priority="2" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="JC" from="J" to="C" priority="3" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="CJ" from="C" to="J" priority="3" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="CN" from="C" to="N" priority="3" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="NC" from="N" to="C" priority="3" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="JS" from="J" to="S" priority="3" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
    <edge id="SJ" from="S" to="J" priority="3" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="4.0"/>
        <lane index="1" disallow="pedestrian" width="4.0"/>
    </edge>
</edges>
