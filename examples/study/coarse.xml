<?xml version="1.0" encoding="UTF-8" ?>
<!-- A quick 2-D variant of founding2d.xml meant to finish on 2 cores: flume2d_coarse.xml at
     dp 5 mm (10 particles over the 0.05 m depth), B111 and B112 at all five positions, both
     scales (2 breaking + 20 boulder cases). B121 is listed too, to show the 2-D warning (it
     differs from B111 only in W): 30 boulder cases in all.
     Times: the crest leaves the piston at ~0.4 s and, at c = sqrt(g (h + H)) = 0.86 m/s,
     reaches the toe (x = 1.65 m) at ~1.7 s and X_b ~ 2 m at ~2.1 s (estimate, to be replaced
     by the t_b of breaking.json); the breaking run stops at 3 s, the boulder runs at 4 s,
     about 2 s after breaking (x sqrt(20) at scale 20). docs/campaign.md. -->
<study name="coarse">
    <basecase file="../flume2d_coarse.xml" />
    <slope toex="1.65" toez="0" gradient="0.1" />
    <boulder name="B111" length="0.01" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B112" length="0.01" width="0.01" height="0.02" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B121" length="0.01" width="0.02" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <positions ratios="0.95 0.975 1.0 1.025 1.05" />
    <scales values="1 20" />
    <run breaking_tmax="3" boulder_tmax="4" />
    <dp value="0.005" />
</study>
