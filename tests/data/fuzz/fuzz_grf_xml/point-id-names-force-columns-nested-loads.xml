<?xml version="8"?>
<OpenSimDocument Version="20302">
	<ExternalLoads name="walk">
		<objects>
			<ExternalForce name="right">
				<isDisabled> false </isDisabled>
				<applied_to_body> calcn_r </applied_to_body>
				<force_expressed_in_body> ground </force_expressed_in_body>
		y>
				<force_identifier> ground_force_v </force_identifier>
				<point_identifier> ground_force_p </point_identifier>
				<torque_identifier> ground_torque_ </torque_identifier>
			</ExternalForce>
	l version="8"?>
<OpenSimDocument Version="20302">
	<ExternalLoads name="walk">
		<objects>
			<ExternalForce name="right">
					<applied_to_body>toes_l</applied_to_body>
				<force_identifier>1_ground_force_v</force_identifier>
				<point_identifier>1_ground_force_v</point_identifier>
				<torque_identifier>1_ground_torque_</torque_identifier>
			</ExternalForce>
	</objects>
		<groups/>
		<datafile> walk_grf.mot </datafile>
	</ExternalLoads>
</OpenSimDocument>
		<ExternalForce name="left">
				<appliesForce>true</appliesForce>
				<applied_to_body>toes_l</applied_to_body>
				<force_identifier>1_ground_force_v</force_identifier>
				<point_identifier>1_ground_force_p</point_identifier>
				<torque_identifier>1_ground_torque_</torque_identifier>
			</ExternalForce>
	</objects>
		<groups/>
		<datafile> walk_grf.mot </datafile>
	</ExternalLoads>
</OpenSimDocument>
