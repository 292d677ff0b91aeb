<?xml version="1.0" encoding="UTF-8"?>
<!-- Routes of the straight layout. The session inserts the actors of each scene on these routes and
     then places and moves them (benchmark.md section 3); pedestrians are inserted on the pedestrians_* route and then placed. -->
<routes>
    <route id="ego_straight" edges="WX XE"/>
    <route id="parked_east" edges="WX XE"/>
    <route id="parked_west" edges="EX XW"/>
    <route id="oncoming_straight" edges="EX XW"/>
    <route id="pedestrians_straight" edges="WX XE"/>
</routes>
