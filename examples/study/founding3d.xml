<?xml version="1.0" encoding="UTF-8" ?>
<!-- The founding study's boulder campaign in the 3-D flume (0.1 m wide): the boulders of
     founding2d.xml centred on the flume's mid-plane y = 0.05 m, small and 20x scale. The
     breaking point comes from the 2-D flume (surge post breaking is 2-D only; the flume's
     x-z section is the same). docs/campaign.md. -->
<study name="founding3d">
    <basecase file="../flume3d.xml" />
    <breaking basecase="../flume2d.xml" />
    <slope toex="1.65" toez="0" gradient="0.1" />
    <flume ymid="0.05" />
    <boulder name="B111" length="0.01" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B112" length="0.01" width="0.01" height="0.02" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B121" length="0.01" width="0.02" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B211" length="0.02" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <positions ratios="0.95 0.975 1.0 1.025 1.05" />
    <scales values="1 20" />
</study>
