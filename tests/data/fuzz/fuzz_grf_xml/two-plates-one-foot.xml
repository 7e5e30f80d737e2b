<ExternalLoads><objects>
<ExternalForce name="FP1"><applied_to_body>r_foot</applied_to_body><force_identifier>ground_force_v</force_identifier><point_identifier>ground_force_p</point_identifier></ExternalForce>
<ExternalForce name="FP2"><applied_to_body>foot_right</applied_to_body><force_identifier>a_v</force_identifier><point_identifier>a_p</point_identifier><torque_identifier>a_t</torque_identifier></ExternalForce>
<ExternalForce name="off"><isDisabled>true</isDisabled><applied_to_body>pelvis</applied_to_body><force_identifier>x</force_identifier></ExternalForce>
</objects><datafile>..\data\grf.mot</datafile></ExternalLoads>
