<?xml version="1.0"?>
<!DOCTYPE l [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">]>
<ExternalLoads><objects><ExternalForce name="&c;"><applied_to_body>calcn_r</applied_to_body><force_identifier>&c;</force_identifier></ExternalForce></objects></ExternalLoads>
