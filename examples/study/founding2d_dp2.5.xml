<?xml version="1.0" encoding="UTF-8" ?>
<!-- The founding study in 2-D at dp 2.5 mm (H/dp = 10, 20 particles over the 0.05 m depth):
     flume2d_coarse.xml (the geometry of flume2d.xml at its own dp 2.5 mm lattice), the four
     boulders at five positions around X_b, scales 1 and 20. The boulder runs go to the
     case's TimeMax, 6 s (x sqrt(20) at scale 20; the crest breaks at ~2.3 s); a boulder
     still moving then runs on from its checkpoint up to 10 s, and the results page flags one
     still moving at the end. In 2-D B121 gives B111's case (a case is per metre of width):
     it is B111's width twin, its rows copied from B111's runs. place="similar": the scale-20
     boulders at 20 times their scale-1 position, so that the particle lattice meets them as
     at scale 1 (docs/campaign.md, "A boulder moved by still water"). Then the convergence subset
     at dp 1.25 mm into DIR/convergence. docs/campaign.md; the campaign writes its results
     page, docs/study.md. -->
<study name="founding2d_dp2.5">
    <basecase file="../flume2d_coarse.xml" />
    <slope toex="1.65" toez="0" gradient="0.1" />
    <boulder name="B111" length="0.01" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B112" length="0.01" width="0.01" height="0.02" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B211" length="0.02" width="0.01" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <boulder name="B121" length="0.01" width="0.02" height="0.01" density="2015" kfric="0.6" restitution="0.3" />
    <positions ratios="0.95 0.975 1.0 1.025 1.05" place="similar" />
    <scales values="1 20" />
    <run breaking_tmax="3" settle_tmax="10" />
    <!-- the convergence subset: B111 and B211 on the same flume at dp 1.25 mm (flume2d.xml,
         its own lattice), at scale 1, compared case by case on the page -->
    <convergence basecase="../flume2d.xml" boulders="B111 B211" positions="0.95 1.0 1.05" scales="1" />
    <report page="../../docs/study.md" />
</study>
