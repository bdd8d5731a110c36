<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="showme_task">
    <BehaviorTree ID="showme_task">
        <Sequence name="showme_task">
            <Sequence name="activity_1(right_hand, cup_1)">
                <MoveTo name="move_to(cup_1)" target="cup_1" relative_pose="-0.024944793692370348;0.016198972869437001;0.089496461517289891;0;0;0.82884718548835168;0.55947506030924909"/>
                <Grasp name="grasp(cup_1)" object="cup_1"/>
                <MoveTo name="move_to(tray)" target="tray" object="cup_1" relative_pose="0.084451184001850366;-0.016807363519507623;0.059834766690430523;0;0;0.038131606030435874;0.99927272584692306"/>
                <Release name="release(cup_1)" object="cup_1"/>
            </Sequence>
            <Sequence name="activity_2(right_hand, cup_2)">
                <MoveTo name="move_to(cup_2)" target="cup_2" relative_pose="-0.024864893690531457;0.016625977656362589;0.089609605689406971;0;0;0.97153103907352567;0.23691230469672858"/>
                <Grasp name="grasp(cup_2)" object="cup_2"/>
                <MoveTo name="move_to(tray)" target="tray" object="cup_2" relative_pose="-0.086029081583278488;-0.02026308149089584;0.059623898333109958;0;0;-0.31117107536466765;0.95035391400067193"/>
                <Release name="release(cup_2)" object="cup_2"/>
            </Sequence>
        </Sequence>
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
