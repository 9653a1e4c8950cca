<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPHERIC benchmark 2 (Kleefsman et al. 2005): 3-D dam break on a box, the case
     DualSPHysics uses for its own performance tests. Tank 3.22 x 1 x 1 m (open top), water
     column 1.228 x 1 x 0.55 m at the far end (x = 1.992 .. 3.22), box obstacle
     0.161 x 0.403 x 0.161 m at x = 0.6635, centred in y. dp 0.025, h = 2 dp, DBC, Wendland,
     symplectic, artificial viscosity 0.001 (ViscoBoundFactor 0), DensityDT 3.
     bench/spheric2_3d.sh runs it. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <hdp value="2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.025" units_comment="metres (m)">
                <pointmin x="-0.15" y="-0.15" z="-0.15" />
                <pointmax x="3.37" y="1.15" z="1.15" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.992" y="0" z="0" />
                        <size x="1.228" y="1" z="0.55" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="3.22" y="1" z="1" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6635" y="0.2985" z="0" />
                        <size x="0.161" y="0.403" z="0.161" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="Artificial" />
            <parameter key="Visco" value="0.001" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="3" comment="Fourtakas (full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Boundary" value="1" comment="1:DBC" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="TimeMax" value="1.0" />
            <parameter key="TimeOut" value="0.01" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="PartsOutMax" value="1" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
