<?xml version="1.0" encoding="UTF-8" ?>
<!-- Bingham dam break (2-D), implicit viscous term, with the L-box's wall model: the case of
     bingham_dambreak2d_implicit_Def.xml with ViscoBoundFactor 0.1 for the yield part of the wall
     stress and ViscoBoundPlasticSlipLength 0.01 m for its plastic part (a factor of
     1.15 dp / (1.15 dp + b_p) = 0.365 at dp 0.005). It is the CPU/GPU parity case of that wall
     model (bench/gpu_check.sh runs every case here on both engines). -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.005" units_comment="metres (m)">
                <pointmin x="-0.05" y="0" z="-0.05" />
                <pointmax x="1.05" y="0" z="0.45" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.25" y="0" z="0.25" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.015" y="0" z="-0.015" />
                        <size x="1.03" y="0" z="0.015" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.015" y="0" z="0" />
                        <size x="0.015" y="0" z="0.4" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.0" y="0" z="0" />
                        <size x="0.015" y="0" z="0.4" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="2" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="0" comment="unused: the phase gives the viscosity" />
            <parameter key="ViscoBoundFactor" value="0.1" comment="the yield part of the wall stress" />
            <parameter key="ViscoBoundPlasticSlipLength" value="0.01" units_comment="m" comment="the plastic part: Navier slip length" />
            <parameter key="DensityDT" value="2" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="1.5" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="ViscoImplicit" value="1" comment="backward-Euler viscous term: no viscous step limit" />
            <parameter key="ViscoImplicitTolerance" value="1e-6" comment="velocity error / velocity per solve" />
            <parameter key="ViscoImplicitPicard" value="0" comment="0: viscosity lagged from the start of each update" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="1000" />
                    <visco value="0.0015" comment="kinematic plastic viscosity, m^2/s (1.5 Pa s)" />
                    <tau_yield value="0.44" comment="yield stress / density, Pa m^3/kg (440 Pa)" />
                    <HBP_m value="100" comment="Papanastasiou exponent, s" />
                    <HBP_n value="1" />
                </phase>
            </nnphases>
        </special>
    </execution>
</case>
