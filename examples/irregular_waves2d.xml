<?xml version="1.0" encoding="UTF-8" ?>
<!-- Irregular waves from a piston (issue 16: the irregular wavemaker's validation), the way
     DualSPHysics' wave examples write them: execution/special/wavepaddles/piston_spectrum,
     a JONSWAP sea (gamma 3.3) of significant height Hs = 0.04 m and peak period Tp = 1.0 s
     in still water d = 0.148 m (kd = 0.86 at the peak, L = 1.08 m; Hs/d = 0.27), 50
     components at random places in equal bands over [fp/2, 3 fp], first order, a 2 s ramp.
     dp = 4 mm: Hs/dp = 10, the issue's coarsest resolution. Piston face (real surface) at
     x = 0.1 m; end wall at x = 2.5 m; a damping zone from x = 1.3 m (1.1 L before the wall)
     to full strength at the wall. Gauges 0.35 and 0.5 m from the piston face (x = 0.45,
     0.6). tests/validation/test_wavemaker_validation.cpp runs it and compares Hm0 at the
     gauges with the linear sea the paddle is driven for over the same window; docs/waves.md
     gives what it measures.
     Solver as examples/regular_waves2d.xml: laminar viscosity, DensityDT 3, mDBC,
     coefsound 10. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.004" units_comment="metres (m)">
                <!-- lattice offset by dp/2: the real wall surfaces lie at x = 0, 1.7, z = 0
                     and on the piston face x = 0.1 -->
                <pointref x="-0.002" y="0" z="-0.002" />
                <pointmin x="-0.04" y="0" z="-0.04" />
                <pointmax x="2.54" y="0" z="0.35" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- flume (mkbound 0): bed and end walls, 0.26 m high -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="-0.002" y="-1" z="-0.002" />
                        <size x="2.504" y="2" z="0.264" />
                    </drawbox>
                    <!-- piston (mkbound 10): 4 layers, its face at x = 0.1 m -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.086" y="-1" z="0.002" />
                        <size x="0.012" y="2" z="0.258" />
                    </drawbox>
                    <!-- still water 0.148 m deep in front of the piston (37 rows) -->
                    <setmkfluid mk="0" />
                    <fillbox x="1.2" y="0.0" z="0.05">
                        <modefill>void</modefill>
                        <point x="0.1" y="-1" z="0" />
                        <size x="2.4" y="2" z="0.148" />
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
                <piston_spectrum>
                    <mkbound value="10" />
                    <start value="0" />
                    <duration value="0" comment="to the end of the run" />
                    <depth value="0.148" />
                    <pistondir x="1" y="0" z="0" />
                    <spectrum value="jonswap" />
                    <discretization value="random" />
                    <waveorder value="1" />
                    <waveheight value="0.04" comment="significant height Hs = Hm0" />
                    <waveperiod value="1.0" comment="peak period Tp" />
                    <gainstroke value="1" />
                    <peakcoef value="3.3" />
                    <waves value="50" />
                    <randomseed value="2" />
                    <serieini value="0" autofit="true" />
                    <ramptime value="2" />
                </piston_spectrum>
            </wavepaddles>
            <damping>
                <dampingzone>
                    <limitmin x="1.3" y="0" z="0" />
                    <limitmax x="2.5" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
            <gauges>
                <default>
                    <computedt value="0.01" />
                </default>
                <swl name="x0.45">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.45" y="0.0" z="0" />
                    <point2 x="0.45" y="0.0" z="0.25" />
                </swl>
                <swl name="x0.6">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.6" y="0.0" z="0" />
                    <point2 x="0.6" y="0.0" z="0.25" />
                </swl>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="Laminar" />
            <parameter key="Visco" value="0.000001" comment="water's kinematic viscosity" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="3" comment="Fourtakas (full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Boundary" value="2" comment="mDBC" />
            <parameter key="SlipMode" value="1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="8" comment="3-8 s, after the ramp and the front of the sea: the record at the gauges" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="PartsOutMax" value="1" />
        </parameters>
    </execution>
</case>
