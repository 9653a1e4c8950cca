<?xml version="1.0" encoding="UTF-8" ?>
<!-- The founding study's boulder campaign, 2-D (x-z) small flume and its 20x scale:
     four boulders (L x W x H, cm) at five positions around the breaking point X_b of the
     solitary wave on the 1:10 slope. Run: surge campaign examples/study/founding2d.xml
     (docs/campaign.md). In 2-D a case is per metre of width, so B121 behaves as B111:
     surge campaign warns about it; use founding3d.xml to see the width matter. -->
<study name="founding2d">
    <basecase file="../flume2d.xml" />
    <!-- the slope's surface line as drawn in flume2d.xml: from (1.65, 0), 1:10 -->
    <slope toex="1.65" toez="0" gradient="0.1" />
    <boulder name="B111" length="0.01" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B112" length="0.01" width="0.01" height="0.02" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B121" length="0.01" width="0.02" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B211" length="0.02" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <positions ratios="0.95 0.975 1.0 1.025 1.05" />
    <scales values="1 20" />
</study>
