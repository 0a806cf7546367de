<?xml version="1.0" encoding="UTF-8" ?>
<!-- L-box of the paper (PHYSICS.md section 4; Results of ../shared/seed): a box 40 cm long (x), 10 cm wide
     (y), 30 cm high (z); a gate across it at x = 15 cm is lifted to leave a 10 cm opening above the bottom;
     the gel behind the gate flows along +x. Given by the paper: the box, the opening, yield stress 440 Pa,
     viscosity 1.5 Pa s, a water-based gel (density 1000 kg/m^3), fibres at 0.5 % volume fraction.
     Assumed (not in the paper; each is a parameter of this file; the study behind them is
     bench/lbox_param_study.sh, bench/results/lbox_param_study.md):
     - reservoir length 15 cm (gate at x = 0.15 m) and fill height 25 cm: the paper's Fig. 2 shows a
       reservoir behind the gate, filled below the rim; a 10 cm reservoir holds too little gel (the 2-D
       yield-stress estimate of the final length, A = 0.2 L^1.5 m^2 for 440 Pa, gives 25 cm for
       10 x 25 cm and 33 cm for 15 x 25 cm), and with 15 x 25 cm the front is near the 32 cm mark at 0.6 s;
     - gate lifted at 1 m/s, i.e. fully open after 0.1 s (lifted by hand, quickly; 0.5 and 2 m/s move
       the front at 0.6 s by -2.5 and +1.3 cm);
     - wall slip: ViscoBoundFactor 0.1, i.e. the walls take a tenth of the no-slip viscous stress. For a
       Newtonian fluid that is a slip length of about 10 dp, which changes with dp
       (bench/results/wall_slip_study.md); for this gel sliding as a plug the wall stress is about the
       factor times the yield stress at any dp, and a fixed slip length (ViscoBoundSlipLength 0.1035 m,
       the same wall at dp 0.01) held the front back at coarse dp instead: 19.9 and 23.6 cm at dp 0.015
       and 0.0125 against 26.9 and 27.3 (bench/results/lbox_resolution.md). So the factor stays.
       Carbopol-type gels slip strongly on smooth acrylic walls; with no-slip walls the yield stress on the
       two side walls nearly carries the column (2 x 0.25 m x 440 Pa = 220 N/m against 245 N/m of weight)
       and the gel hardly leaves the reservoir; with free slip (0) it reaches the end wall by 0.35 s;
       0.25 gives 19 cm at 0.55 s; 0.1 gives 30 cm at 0.6 s, decelerating (dp 0.01, m = 1 s);
     - Papanastasiou m = 100 s with implicit viscosity (ViscoImplicit 1), no viscosity cap: below a shear
       rate of about 0.01 1/s the gel stands still, as a yield-stress gel does. At m = 1 s it crept on as a
       441 Pa s liquid (30 cm at 0.6 s, still at half its peak speed: never "nearly stopped"). Explicitly
       m = 100 s would need about 7e5 steps for 0.6 s at dp 0.01 (viscous limit 8.5e-7 s); implicitly
       the acoustic limit sets the step (about 4000 steps). CG tolerance 1e-4 (the default is 1e-6): at
       dp 0.01 it takes 5.4 instead of 25.8 CG iterations per step and moves the front at 0.6 s by
       -0.15 mm (25.425 against 25.44 cm) and the wall bands by 0.001; at dp 0.015 1e-3 takes 1.9
       and moves the front by -0.4 mm (bench/results/tradeoff/implicit_tolerance.csv);
     - coefh 0.75 (h = 1.3 dp, DualSPHysics' usual is 1.0, h = 1.73 dp): the gel beyond the gate is a
       layer a few cm thick, and the wider kernel holds it back (the slump-flow study,
       bench/results/slump_study.md: a 3.7 cm layer spread 25-34 % short with h = 1.73 dp, 12-13 % with
       1.3 dp). At dp 0.01 with coefh 1.0 this L-box front stopped at 24.5 cm, with 0.75 at 25.4 cm;
     - fibre aspect ratio 50 (e.g. 25 mm x 0.5 mm synthetic fibres), C_I = 0.01 (a dilute suspension,
       nf = 0.5 % of r = 50: phi r = 0.25, the semi-dilute range where C_I ~ 0.01 is usual), IBOF
       closure, isotropic start (the gel was mixed).
     Result at dp 0.01 (2026-12-14, 7.1 k particles, about 5 minutes on one core): the front peaks at
     0.44 m/s and stands at 28.6 cm at 0.6 s (0.004 m/s); beyond the gate the 1 cm side-wall bands have
     a_yy 0.12 and a_xx 0.70 > centre 0.56, centre lambda_max 0.56. The experiment's front is at 32 cm:
     with these assumptions the gel stops 3.4 cm short (26.9, 27.3, 28.6, 28.7, 28.9 cm at dp 0.015,
     0.0125, 0.01, 0.0075, 0.005; 25.6 cm at 1.1 M particles, dp 0.0016, because
     ViscoBoundFactor stiffens the plastic part of the wall stress as 1/dp: bench/results/lbox_resolution.md;
     ViscoBoundPlasticSlipLength 0.1035 would keep that part the same at every dp, CPU engine only
     for now). With free-slip walls (ViscoBoundFactor 0) it runs to 38 cm. Until 2026-12-14 the gate
     was drawn over the tank's floor and side walls and lifted them with it (holes that held the gel back by 3-5 cm and, at 1 M particles,
     let 6066 particles fall out); the tank is now drawn again after the gate.
     The study of reservoir, gate speed and wall slip (bench/results/lbox_param_study.md) was made at
     m = 1 s with the arithmetic pair viscosity and is out of date.
     TimeMax 0.65 s covers the 0.6 s of the paper's observation with a snapshot after it.
     The 32 cm mark is read from the back wall (x = 0). -->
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
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="0.75" comment="h = 1.3 dp: resolves the thin layer beyond the gate, see the header" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-0.05" y="-0.05" z="-0.05" />
                <pointmax x="0.45" y="0.15" z="0.45" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.15" y="0.1" z="0.25" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.4" y="0.1" z="0.3" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox comment="the gate">
                        <boxfill>solid</boxfill>
                        <point x="0.15" y="0" z="0" />
                        <size x="0.01" y="0.1" z="0.3" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox comment="the tank again, over the gate's edges: else the gate lifts the floor and side walls under it and leaves holes">
                        <boxfill>bottom | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.4" y="0.1" z="0.3" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="0.1" comment="10 cm at 1 m/s, then it stays">
                    <vel x="0" y="0" z="1" />
                </mvrect>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
            <parameter key="ViscoImplicit" value="1" comment="backward-Euler viscous term: the acoustic step at m = 100 s" />
            <parameter key="ViscoImplicitTolerance" value="1e-4" comment="relative residual; 1e-6 needs 4-5x the CG iterations for the same result (header)" />
            <parameter key="Kernel" value="2" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="laminar; the phase gives the viscosity" />
            <parameter key="Visco" value="0" />
            <parameter key="ViscoBoundFactor" value="0.1" comment="partial wall slip, see the header" />
            <parameter key="DensityDT" value="2" comment="Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="0.65" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" units_comment="seconds" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="1000" />
                    <visco value="0.0015" comment="1.5 Pa s / 1000 kg/m^3" />
                    <tau_yield value="0.44" comment="440 Pa / 1000 kg/m^3" />
                    <HBP_m value="100" comment="assumed, see the header" />
                    <HBP_n value="1" />
                </phase>
            </nnphases>
            <fibres mkfluid="0">
                <volumefraction value="0.005" />
                <aspectratio value="50" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
            </fibres>
        </special>
    </execution>
</case>
