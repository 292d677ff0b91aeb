<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:41:45.923425+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="straight.nod.xml"/>
        <edge-files value="straight.edg.xml"/>
        <connection-files value="straight.con.xml"/>
    </input>

    <output>
        <output-file value="straight.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,0.00" origBoundary="0.00,0.00,300.00,0.00" projParameter="!"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.00" width="4.00" shape="300.00,4.00 300.00,8.00 300.00,-8.00 300.00,-4.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.00" width="4.00" shape="0.00,-4.00 0.00,-8.00 0.00,8.00 0.00,4.00"/>
    </edge>
    <edge id=":X_0" function="internal">
        <lane id=":X_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="4.00" shape="90.50,2.00 86.50,2.00"/>
    </edge>
    <edge id=":X_1" function="internal">
        <lane id=":X_1_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="4.00" shape="86.50,-2.00 90.50,-2.00"/>
    </edge>
    <edge id=":X_c0" function="crossing" crossingEdges="XW WX">
        <lane id=":X_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="4.00" shape="88.50,4.00 88.50,-4.00" outlineShape="86.50,4.10 86.50,-4.10 90.50,-5.00 90.50,-8.00 86.50,-8.00 86.50,-4.00 90.50,-4.00 90.50,4.00"/>
    </edge>
    <edge id=":X_w0" function="walkingarea">
        <lane id=":X_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="90.50,4.00 86.50,4.00 86.50,8.00 90.50,8.00 90.50,4.00"/>
    </edge>
    <edge id=":X_w1" function="walkingarea">
        <lane id=":X_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.22" width="4.00" shape="90.50,-4.00 90.50,-8.00 86.50,-8.00 86.50,-4.00 90.50,-4.00"/>
    </edge>

    <edge id="EX" from="E" to="X" priority="2">
        <lane id="EX_0" index="0" allow="pedestrian" speed="13.89" length="209.50" width="4.00" shape="300.00,6.00 90.50,6.00"/>
        <lane id="EX_1" index="1" disallow="pedestrian" speed="13.89" length="209.50" width="4.00" shape="300.00,2.00 90.50,2.00"/>
    </edge>
    <edge id="WX" from="W" to="X" priority="2">
        <lane id="WX_0" index="0" allow="pedestrian" speed="13.89" length="86.50" width="4.00" shape="0.00,-6.00 86.50,-6.00"/>
        <lane id="WX_1" index="1" disallow="pedestrian" speed="13.89" length="86.50" width="4.00" shape="0.00,-2.00 86.50,-2.00"/>
    </edge>
    <edge id="XE" from="X" to="E" priority="2">
        <lane id="XE_0" index="0" allow="pedestrian" speed="13.89" length="209.50" width="4.00" shape="90.50,-6.00 300.00,-6.00"/>
        <lane id="XE_1" index="1" disallow="pedestrian" speed="13.89" length="209.50" width="4.00" shape="90.50,-2.00 300.00,-2.00"/>
    </edge>
    <edge id="XW" from="X" to="W" priority="2">
        <lane id="XW_0" index="0" allow="pedestrian" speed="13.89" length="86.50" width="4.00" shape="86.50,6.00 0.00,6.00"/>
        <lane id="XW_1" index="1" disallow="pedestrian" speed="13.89" length="86.50" width="4.00" shape="86.50,2.00 0.00,2.00"/>
    </edge>

    <junction id="E" type="dead_end" x="300.00" y="0.00" incLanes="XE_0 XE_1" intLanes="" shape="300.00,0.00 300.00,-8.00 300.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="XW_0 XW_1" intLanes="" shape="0.00,0.00 0.00,8.00 0.00,0.00"/>
    <junction id="X" type="priority" x="88.50" y="0.00" incLanes="EX_0 EX_1 WX_0 WX_1 :X_w0_0" intLanes=":X_0_0 :X_1_0 :X_c0_0" shape="90.50,8.00 90.50,-8.00 86.50,-8.00 86.50,8.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <connection from="EX" to="XW" fromLane="1" toLane="1" via=":X_0_0" dir="s" state="M"/>
    <connection from="WX" to="XE" fromLane="1" toLane="1" via=":X_1_0" dir="s" state="M"/>

    <connection from=":X_0" to="XW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":X_1" to="XE" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":E_w0" to="EX" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="XE" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="WX" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="XW" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_c0" to=":X_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_w0" to=":X_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":X_w0" to="XW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EX" to=":X_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_w1" to="XE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="WX" to=":X_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
