asmrep 1
use std::formats::NF
block{unit=NF
material="clay brick"}



pattern   {
	bond	=	running
	offset=1/2
	head_joint=10mm
}
layout{
align=wall_center
anchor=joint_center
shift=-5mm
edge{joint_range=8mm..14mm}
}
