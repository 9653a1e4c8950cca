<?xml version="1.0" encoding="UTF-8" ?>
<!-- *** Small 2-D dam break with DualSPHysics' <shifting> section (_FmtXML_Shifting.xml):  *** -->
<!-- *** full shifting with the free-surface threshold, in two zones: a box by its size over  *** -->
<!-- *** the column's left half, and one by its edge vectors turned by -45 degrees about y. *** -->
<!-- *** The parameter Shifting 0 is overridden by the section's mode 3 (a note says so).     *** -->
<case>
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="50" auto="false" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
            <h value="0" auto="true" units_comment="metres (m)" />
            <b value="0" auto="true" units_comment="Pascal (Pa)" />
            <massbound value="0" auto="true" units_comment="kg" />
            <massfluid value="0" auto="true" units_comment="kg" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="0.8" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.3" y="2" z="0.3" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.6" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <shifting>
                <mode value="3" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full" />
                <coefficient value="-2" />
                <fsthreshold value="1.5" comment="Threshold to detect free surface (2-D: 1.5)" />
                <shiftingzone>
                    <posref x="0" y="0" z="0" comment="Domain reference position" />
                    <size x="0.15" y="0" z="0.8" />
                </shiftingzone>
                <shiftingzone>
                    <posref x="0.6" y="-0.5" z="0" />
                    <vecx x="0.3" y="0" z="0" />
                    <vecy x="0" y="1" z="0" />
                    <vecz x="0" y="0" z="0.3" />
                    <rotateaxis angle="-45" anglesunits="degrees">
                        <point1 x="0.6" y="0" z="0" />
                        <point2 x="0.6" y="1" z="0" />
                    </rotateaxis>
                </shiftingzone>
            </shifting>
        </special>
        <parameters>
            <parameter key="Shifting" value="0" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="TimeMax" value="1.5" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
        </parameters>
    </execution>
</case>
