<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
    <BehaviorTree ID="t">
        <Fallback>
            <MovePattern object="cup" target="tray" pattern="0;0;0;0;0;0;1|0.1;0.2;0.3;0;0;0.7071068;0.7071068"/>
            <MoveAway object="cup" release_pose="1;2;3;0;0;0;1"/>
        </Fallback>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="MoveTo">
            <input_port name="target" type="std::string">Object to move to (the reference of relative_pose)</input_port>
            <input_port name="object" type="std::string" default="">Object held while moving; omitted when approaching a grasp</input_port>
            <input_port name="relative_pose" type="showme::Pose">Demonstrated transform x;y;z;qx;qy;qz;qw: hand w.r.t. target for a grasp, held object w.r.t. target for a placement</input_port>
        </Action>
        <Action ID="Grasp">
            <input_port name="object" type="std::string">Object to grasp</input_port>
        </Action>
        <Action ID="Release">
            <input_port name="object" type="std::string">Object to release</input_port>
        </Action>
        <Action ID="MovePattern">
            <input_port name="object" type="std::string">Object held while following the pattern</input_port>
            <input_port name="target" type="std::string">Object the pattern is relative to</input_port>
            <input_port name="pattern" type="std::vector&lt;showme::Pose&gt;">Demonstrated path of the held object w.r.t. target: poses x;y;z;qx;qy;qz;qw separated by '|'</input_port>
        </Action>
        <Action ID="MoveAway">
            <input_port name="object" type="std::string">Object held, put down away from any background object</input_port>
            <input_port name="release_pose" type="showme::Pose">Demonstrated release pose x;y;z;qx;qy;qz;qw of the held object</input_port>
        </Action>
    </TreeNodesModel>
</root>
