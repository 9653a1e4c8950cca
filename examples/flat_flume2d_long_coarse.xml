<?xml version="1.0" encoding="UTF-8" ?>
<!-- The long coarse flat flume (issue 14, numerical dissipation by scheme), dp = 2.5 mm
     (H/dp = 10): examples/flat_flume2d_coarse.xml (its solver settings: Wendland, symplectic,
     artificial viscosity alpha = 0.0125, DensityDT 3 with delta = 0.05, mDBC,
     ViscoBoundFactor 0, coefh 1.2, CFL 0.2, coefsound 20) with 2.0 m of water in front of the
     piston instead of 1.3 m, so that gauges 0.05, 0.25, 0.5, 1.0 and 1.5 m from the piston
     face (x = 0.15, 0.35, 0.6, 1.1, 1.6 m) see the crest pass before the wave reflected at the
     end wall (x = 2.1 m) returns: its front (eta = 0.01 H, 0.25 m ahead of the crest) reaches
     the wall at t ~ 2.4 s, the crest has passed x = 1.6 m by t ~ 2.15 s.
     flat_flume2d_long_coarse_riemann.xml is the same case with the Riemann scheme;
     docs/waves.md (numerical dissipation by scheme) gives what both measure. -->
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
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.0025" units_comment="metres (m)">
                <!-- lattice offset by dp/2 so that the real wall surfaces (dp/2 beyond the outer
                     particles) lie at x = 0 and 1.4, z = 0 and on the piston face x = 0.1 -->
                <pointref x="-0.00125" y="0" z="-0.00125" />
                <pointmin x="-0.02" y="0" z="-0.02" />
                <pointmax x="2.12" y="0" z="0.17" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- flume (mkbound 0): bed and end walls, 0.15 m high -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="-0.00125" y="-1" z="-0.00125" />
                        <size x="2.1025" y="2" z="0.1525" />
                    </drawbox>
                    <!-- piston (mkbound 10): 4 layers, its face (real surface) at x = 0.1 m -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.09125" y="-1" z="0.00125" />
                        <size x="0.0075" y="2" z="0.14" />
                    </drawbox>
                    <!-- still water 0.05 m deep in front of the piston -->
                    <setmkfluid mk="0" />
                    <fillbox x="0.8" y="0.0" z="0.02">
                        <modefill>void</modefill>
                        <point x="0.1" y="-1" z="0" />
                        <size x="2.0" y="2" z="0.05" />
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <piston_solitary>
                    <mkbound value="10" />
                    <theory value="2" comment="Boussinesq (Goring 1978)" />
                    <start value="0" />
                    <depth value="0.05" />
                    <pistondir x="1" y="0" z="0" />
                    <durationcoef value="1" />
                    <waveheight value="0.025" />
                </piston_solitary>
            </wavepaddles>
            <gauges>
                <default>
                    <computedt value="0.002" />
                </default>
                <swl name="x0.15">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.15" y="0.0" z="0" />
                    <point2 x="0.15" y="0.0" z="0.12" />
                </swl>
                <swl name="x0.35">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.35" y="0.0" z="0" />
                    <point2 x="0.35" y="0.0" z="0.12" />
                </swl>
                <swl name="x0.6">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.6" y="0.0" z="0" />
                    <point2 x="0.6" y="0.0" z="0.12" />
                </swl>
                <swl name="x1.1">
                    <pointdp coefdp="0.25" />
                    <point0 x="1.1" y="0.0" z="0" />
                    <point2 x="1.1" y="0.0" z="0.12" />
                </swl>
                <swl name="x1.6">
                    <pointdp coefdp="0.25" />
                    <point0 x="1.6" y="0.0" z="0" />
                    <point2 x="1.6" y="0.0" z="0.12" />
                </swl>
                <velocity name="u0.6">
                    <point x="0.6" y="0.0" z="0.025" />
                </velocity>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="Artificial" />
            <parameter key="Visco" value="0.0125" comment="0.025 x (fine h / this h): the fine run's alpha c0 h" />
            <parameter key="ViscoBoundFactor" value="0" comment="as the fine run" />
            <parameter key="DensityDT" value="3" comment="Fourtakas (full)" />
            <parameter key="DensityDTvalue" value="0.05" comment="0.1 x (fine h / this h): the fine run's delta h c0" />
            <parameter key="Boundary" value="2" comment="mDBC" />
            <parameter key="SlipMode" value="1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="2.4" comment="the crest passes x = 1.6 m by 2.15 s, before the reflection returns" />
            <parameter key="TimeOut" value="0.02" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="PartsOutMax" value="1" />
        </parameters>
    </execution>
</case>
