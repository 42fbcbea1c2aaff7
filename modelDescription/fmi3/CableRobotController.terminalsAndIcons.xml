<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="commands" matchingRule="plug" terminalKind="_CableRobot.Drives" description="The drive commands to the plant">
      <TerminalMemberVariable variableName="u_s" memberName="u_s" variableKind="signal"/>
      <TerminalMemberVariable variableName="u_l1" memberName="u_l1" variableKind="signal"/>
      <TerminalMemberVariable variableName="u_l2" memberName="u_l2" variableKind="signal"/>
    </Terminal>
    <Terminal name="measurements" matchingRule="plug" terminalKind="_CableRobot.Sensors" description="The plant&apos;s sensor signals">
      <TerminalMemberVariable variableName="s_meas" memberName="s_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="l1_meas" memberName="l1_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="l2_meas" memberName="l2_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="F1_meas" memberName="F1_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="F2_meas" memberName="F2_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="acc_x_meas" memberName="acc_x_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="acc_z_meas" memberName="acc_z_meas" variableKind="signal"/>
      <TerminalMemberVariable variableName="omega_meas" memberName="omega_meas" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
