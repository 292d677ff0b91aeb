<?xml version="1.0" encoding="UTF-8"?>
<!-- Routes of the tjunction layout: toward the T (02, 05), away from it (06), left at the T (09). -->
<routes>
    <route id="ego_main" edges="WX XJ"/>
    <route id="ego_away" edges="JX XW"/>
    <route id="ego_left" edges="WX XJ JC CN"/>
    <route id="pedestrians_tjunction" edges="WX XJ"/>
</routes>
