<?xml version="1.0" encoding="UTF-8"?>
<!-- Unprioritised crossings (vehicles keep right of way, as on an unmarked crossing). -->
<connections>
    <crossing node="X" edges="WX XW" priority="false" width="4.0"/>
    <crossing node="C" edges="JC CJ" priority="false" width="4.0"/>
</connections>
