; ModuleID = "mbs_human_walker_point_kinematics_acc4ea7fb7f8e447"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_point_kinematics_acc4ea7fb7f8e447"(double* noalias %"q", double* noalias %"trig", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM") noinline nounwind
{
entry:
  %".10" = getelementptr inbounds double, double* %"trig", i64 11
  %"C_FB_R2" = load double, double* %".10"
  %".12" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".12"
  %".14" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".15" = getelementptr inbounds double, double* %"trig", i64 2
  %"S_FB_R2" = load double, double* %".15"
  %".17" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".17"
  %".19" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".14", %".19"
  %".21" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".22" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".21", %".22"
  %".24" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".25" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0" = fadd double %".24", %".25"
  %".27" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".28" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2" = fsub double %".27", %".28"
  %".30" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".30"
  %".32" = getelementptr inbounds double, double* %"params", i64 96
  %"dpt_trunk_com_z" = load double, double* %".32"
  %".34" = fmul double %"S_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %"q_FB_T1", %".34"
  %".36" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".36"
  %".38" = fmul double %"C_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_z" = fadd double %"q_FB_T3", %".38"
  %".40" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".40"
  %"WD_trunk_com_x" = fmul double %"dpt_trunk_com_z", %"qd_FB_R2"
  %".43" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".44" = fmul double %"C_FB_R2", %".43"
  %".45" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_2" = fadd double %".44", %".45"
  %".47" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".48" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".49" = fmul double %"S_FB_R2", %".48"
  %"V_2_2" = fsub double %".47", %".49"
  %".51" = getelementptr inbounds double, double* %"params", i64 99
  %"dpt_head_z" = load double, double* %".51"
  %".53" = fmul double %"S_FB_R2", %"dpt_head_z"
  %"PT_head_x" = fadd double %"q_FB_T1", %".53"
  %".55" = fmul double %"C_FB_R2", %"dpt_head_z"
  %"PT_head_z" = fadd double %"q_FB_T3", %".55"
  %"WD_head_x" = fmul double %"dpt_head_z", %"qd_FB_R2"
  %".58" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".59" = fmul double %"C_FB_R2", %".58"
  %".60" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_3" = fadd double %".59", %".60"
  %".62" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".63" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".64" = fmul double %"S_FB_R2", %".63"
  %"V_2_3" = fsub double %".62", %".64"
  %".66" = getelementptr inbounds double, double* %"trig", i64 12
  %"C_RHipSag" = load double, double* %".66"
  %".68" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".69" = getelementptr inbounds double, double* %"trig", i64 3
  %"S_RHipSag" = load double, double* %".69"
  %".71" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".68", %".71"
  %".73" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".74" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".73", %".74"
  %".76" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".77" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".76", %".77"
  %".79" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".80" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".79", %".80"
  %".82" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".83" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_4" = fadd double %".82", %".83"
  %".85" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".86" = fmul double %".85", %"S_RHipSag"
  %".87" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".86", %".87"
  %".89" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".90" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".89", %".90"
  %".92" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".93" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_4" = fadd double %".92", %".93"
  %".95" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".95"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".98" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".98"
  %".100" = fmul double %"W_RHipSag_02", %"d_r_shank_z"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".100"
  %".102" = fmul double %"W_RHipSag_22", %"d_r_shank_z"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".102"
  %".104" = getelementptr inbounds double, double* %"trig", i64 13
  %"C_RKneeSag" = load double, double* %".104"
  %".106" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".107" = fadd double %"V_RHipSag_x", %".106"
  %".108" = fmul double %"C_RKneeSag", %".107"
  %".109" = getelementptr inbounds double, double* %"trig", i64 4
  %"S_RKneeSag" = load double, double* %".109"
  %".111" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".108", %".111"
  %".113" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".114" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".115" = fadd double %"V_RHipSag_x", %".114"
  %".116" = fmul double %"S_RKneeSag", %".115"
  %"V_RKneeSag_z" = fadd double %".113", %".116"
  %".118" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".119" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".118", %".119"
  %".121" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".122" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".121", %".122"
  %".124" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_00"
  %".125" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_02"
  %"V_0_5" = fadd double %".124", %".125"
  %".127" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".128" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".127", %".128"
  %".130" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".131" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".130", %".131"
  %".133" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_20"
  %".134" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_22"
  %"V_2_5" = fadd double %".133", %".134"
  %".136" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".136"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".139" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".139"
  %".141" = fmul double %"W_RKneeSag_02", %"d_r_foot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".141"
  %".143" = fmul double %"W_RKneeSag_22", %"d_r_foot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".143"
  %".145" = getelementptr inbounds double, double* %"trig", i64 14
  %"C_RAnkSag" = load double, double* %".145"
  %".147" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".148" = fadd double %"V_RKneeSag_x", %".147"
  %".149" = fmul double %"C_RAnkSag", %".148"
  %".150" = getelementptr inbounds double, double* %"trig", i64 5
  %"S_RAnkSag" = load double, double* %".150"
  %".152" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".149", %".152"
  %".154" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".155" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".156" = fadd double %"V_RKneeSag_x", %".155"
  %".157" = fmul double %"S_RAnkSag", %".156"
  %"V_RAnkSag_z" = fadd double %".154", %".157"
  %".159" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".160" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".159", %".160"
  %".162" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".163" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".162", %".163"
  %".165" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".166" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_6" = fadd double %".165", %".166"
  %".168" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".169" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".168", %".169"
  %".171" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".172" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".171", %".172"
  %".174" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".175" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_6" = fadd double %".174", %".175"
  %".177" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".177"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %".180" = getelementptr inbounds double, double* %"params", i64 109
  %"dpt_r_heel_x" = load double, double* %".180"
  %".182" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %"PT_r_heel_x" = fadd double %"P_RAnkSag_x", %".182"
  %".184" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %"PT_r_heel_z" = fadd double %"P_RAnkSag_z", %".184"
  %".186" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".186", %"dpt_r_heel_x"
  %".188" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".189" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".190" = fmul double %"W_RAnkSag_02", %".189"
  %"V_0_7" = fadd double %".188", %".190"
  %".192" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".193" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".194" = fmul double %"W_RAnkSag_22", %".193"
  %"V_2_7" = fadd double %".192", %".194"
  %".196" = getelementptr inbounds double, double* %"params", i64 112
  %"dpt_r_ball_x" = load double, double* %".196"
  %".198" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %"PT_r_ball_x" = fadd double %"P_RAnkSag_x", %".198"
  %".200" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %"PT_r_ball_z" = fadd double %"P_RAnkSag_z", %".200"
  %".202" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".202", %"dpt_r_ball_x"
  %".204" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".205" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".206" = fmul double %"W_RAnkSag_02", %".205"
  %"V_0_8" = fadd double %".204", %".206"
  %".208" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".209" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".210" = fmul double %"W_RAnkSag_22", %".209"
  %"V_2_8" = fadd double %".208", %".210"
  %".212" = getelementptr inbounds double, double* %"params", i64 115
  %"dpt_r_sole_x" = load double, double* %".212"
  %".214" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_x"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".214"
  %".216" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_x"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".216"
  %".218" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_z" = fmul double %".218", %"dpt_r_sole_x"
  %".220" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".221" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".222" = fmul double %"W_RAnkSag_02", %".221"
  %"V_0_9" = fadd double %".220", %".222"
  %".224" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".225" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".226" = fmul double %"W_RAnkSag_22", %".225"
  %"V_2_9" = fadd double %".224", %".226"
  %".228" = getelementptr inbounds double, double* %"trig", i64 15
  %"C_LHipSag" = load double, double* %".228"
  %".230" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".231" = getelementptr inbounds double, double* %"trig", i64 6
  %"S_LHipSag" = load double, double* %".231"
  %".233" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".230", %".233"
  %".235" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".236" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".235", %".236"
  %".238" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".239" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".238", %".239"
  %".241" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".242" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".241", %".242"
  %".244" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".245" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_10" = fadd double %".244", %".245"
  %".247" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".248" = fmul double %".247", %"S_LHipSag"
  %".249" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".248", %".249"
  %".251" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".252" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".251", %".252"
  %".254" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".255" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_10" = fadd double %".254", %".255"
  %".257" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".257"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".260" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".260"
  %".262" = fmul double %"W_LHipSag_02", %"d_l_shank_z"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".262"
  %".264" = fmul double %"W_LHipSag_22", %"d_l_shank_z"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".264"
  %".266" = getelementptr inbounds double, double* %"trig", i64 16
  %"C_LKneeSag" = load double, double* %".266"
  %".268" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".269" = fadd double %"V_LHipSag_x", %".268"
  %".270" = fmul double %"C_LKneeSag", %".269"
  %".271" = getelementptr inbounds double, double* %"trig", i64 7
  %"S_LKneeSag" = load double, double* %".271"
  %".273" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".270", %".273"
  %".275" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".276" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".277" = fadd double %"V_LHipSag_x", %".276"
  %".278" = fmul double %"S_LKneeSag", %".277"
  %"V_LKneeSag_z" = fadd double %".275", %".278"
  %".280" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".281" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".280", %".281"
  %".283" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".284" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".283", %".284"
  %".286" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_00"
  %".287" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_02"
  %"V_0_11" = fadd double %".286", %".287"
  %".289" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".290" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".289", %".290"
  %".292" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".293" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".292", %".293"
  %".295" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_20"
  %".296" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_22"
  %"V_2_11" = fadd double %".295", %".296"
  %".298" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".298"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".301" = getelementptr inbounds double, double* %"params", i64 80
  %"d_l_foot_z" = load double, double* %".301"
  %".303" = fmul double %"W_LKneeSag_02", %"d_l_foot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".303"
  %".305" = fmul double %"W_LKneeSag_22", %"d_l_foot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".305"
  %".307" = getelementptr inbounds double, double* %"trig", i64 17
  %"C_LAnkSag" = load double, double* %".307"
  %".309" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".310" = fadd double %"V_LKneeSag_x", %".309"
  %".311" = fmul double %"C_LAnkSag", %".310"
  %".312" = getelementptr inbounds double, double* %"trig", i64 8
  %"S_LAnkSag" = load double, double* %".312"
  %".314" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".311", %".314"
  %".316" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".317" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".318" = fadd double %"V_LKneeSag_x", %".317"
  %".319" = fmul double %"S_LAnkSag", %".318"
  %"V_LAnkSag_z" = fadd double %".316", %".319"
  %".321" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".322" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".321", %".322"
  %".324" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".325" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".324", %".325"
  %".327" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".328" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_12" = fadd double %".327", %".328"
  %".330" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".331" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".330", %".331"
  %".333" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".334" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".333", %".334"
  %".336" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".337" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_12" = fadd double %".336", %".337"
  %".339" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".339"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %".342" = getelementptr inbounds double, double* %"params", i64 127
  %"dpt_l_heel_x" = load double, double* %".342"
  %".344" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %"PT_l_heel_x" = fadd double %"P_LAnkSag_x", %".344"
  %".346" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %"PT_l_heel_z" = fadd double %"P_LAnkSag_z", %".346"
  %".348" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".348", %"dpt_l_heel_x"
  %".350" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".351" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".352" = fmul double %"W_LAnkSag_02", %".351"
  %"V_0_13" = fadd double %".350", %".352"
  %".354" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".355" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".356" = fmul double %"W_LAnkSag_22", %".355"
  %"V_2_13" = fadd double %".354", %".356"
  %".358" = getelementptr inbounds double, double* %"params", i64 130
  %"dpt_l_ball_x" = load double, double* %".358"
  %".360" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %"PT_l_ball_x" = fadd double %"P_LAnkSag_x", %".360"
  %".362" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %"PT_l_ball_z" = fadd double %"P_LAnkSag_z", %".362"
  %".364" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".364", %"dpt_l_ball_x"
  %".366" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".367" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".368" = fmul double %"W_LAnkSag_02", %".367"
  %"V_0_14" = fadd double %".366", %".368"
  %".370" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".371" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".372" = fmul double %"W_LAnkSag_22", %".371"
  %"V_2_14" = fadd double %".370", %".372"
  %".374" = getelementptr inbounds double, double* %"params", i64 133
  %"dpt_l_sole_x" = load double, double* %".374"
  %".376" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_x"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".376"
  %".378" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_x"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".378"
  %".380" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_z" = fmul double %".380", %"dpt_l_sole_x"
  %".382" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".383" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".384" = fmul double %"W_LAnkSag_02", %".383"
  %"V_0_15" = fadd double %".382", %".384"
  %".386" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".387" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".388" = fmul double %"W_LAnkSag_22", %".387"
  %"V_2_15" = fadd double %".386", %".388"
  %".390" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".391" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".392" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".393" = getelementptr inbounds double, double* %"params", i64 14
  %"d_r_thigh_y" = load double, double* %".393"
  %".395" = getelementptr inbounds double, double* %"params", i64 53
  %"d_l_thigh_y" = load double, double* %".395"
  %".397" = getelementptr inbounds double, double* %"P", i64 0
  store double %"q_FB_T1", double* %".397"
  %".399" = getelementptr inbounds double, double* %"P", i64 1
  store double              0x0, double* %".399"
  %".401" = getelementptr inbounds double, double* %"P", i64 2
  store double %"q_FB_T3", double* %".401"
  %".403" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".403"
  %".405" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".405"
  %".407" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".407"
  %".409" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".409"
  %".411" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"qd_FB_R2", double* %".411"
  %".413" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".413"
  %".415" = getelementptr inbounds double, double* %"R", i64 0
  store double %"C_FB_R2", double* %".415"
  %".417" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".417"
  %".419" = getelementptr inbounds double, double* %"R", i64 2
  store double %"S_FB_R2", double* %".419"
  %".421" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".421"
  %".423" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".423"
  %".425" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".425"
  %".427" = getelementptr inbounds double, double* %"R", i64 6
  store double %".390", double* %".427"
  %".429" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".429"
  %".431" = getelementptr inbounds double, double* %"R", i64 8
  store double %"C_FB_R2", double* %".431"
  %".433" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_trunk_com_x", double* %".433"
  %".435" = getelementptr inbounds double, double* %"P", i64 4
  store double              0x0, double* %".435"
  %".437" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_trunk_com_z", double* %".437"
  %".439" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".439"
  %".441" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".441"
  %".443" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".443"
  %".445" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".445"
  %".447" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"qd_FB_R2", double* %".447"
  %".449" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".449"
  %".451" = getelementptr inbounds double, double* %"R", i64 9
  store double %"C_FB_R2", double* %".451"
  %".453" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".453"
  %".455" = getelementptr inbounds double, double* %"R", i64 11
  store double %"S_FB_R2", double* %".455"
  %".457" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".457"
  %".459" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".459"
  %".461" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".461"
  %".463" = getelementptr inbounds double, double* %"R", i64 15
  store double %".391", double* %".463"
  %".465" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".465"
  %".467" = getelementptr inbounds double, double* %"R", i64 17
  store double %"C_FB_R2", double* %".467"
  %".469" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_head_x", double* %".469"
  %".471" = getelementptr inbounds double, double* %"P", i64 7
  store double              0x0, double* %".471"
  %".473" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_head_z", double* %".473"
  %".475" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".475"
  %".477" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".477"
  %".479" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".479"
  %".481" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".481"
  %".483" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"qd_FB_R2", double* %".483"
  %".485" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".485"
  %".487" = getelementptr inbounds double, double* %"R", i64 18
  store double %"C_FB_R2", double* %".487"
  %".489" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".489"
  %".491" = getelementptr inbounds double, double* %"R", i64 20
  store double %"S_FB_R2", double* %".491"
  %".493" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".493"
  %".495" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".495"
  %".497" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".497"
  %".499" = getelementptr inbounds double, double* %"R", i64 24
  store double %".392", double* %".499"
  %".501" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".501"
  %".503" = getelementptr inbounds double, double* %"R", i64 26
  store double %"C_FB_R2", double* %".503"
  %".505" = getelementptr inbounds double, double* %"P", i64 9
  store double %"q_FB_T1", double* %".505"
  %".507" = getelementptr inbounds double, double* %"P", i64 10
  store double %"d_r_thigh_y", double* %".507"
  %".509" = getelementptr inbounds double, double* %"P", i64 11
  store double %"q_FB_T3", double* %".509"
  %".511" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".511"
  %".513" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".513"
  %".515" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".515"
  %".517" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".517"
  %".519" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RHipSag_y", double* %".519"
  %".521" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".521"
  %".523" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RHipSag_00", double* %".523"
  %".525" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".525"
  %".527" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RHipSag_02", double* %".527"
  %".529" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".529"
  %".531" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".531"
  %".533" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".533"
  %".535" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RHipSag_20", double* %".535"
  %".537" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".537"
  %".539" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RHipSag_22", double* %".539"
  %".541" = getelementptr inbounds double, double* %"P", i64 12
  store double %"P_RKneeSag_x", double* %".541"
  %".543" = getelementptr inbounds double, double* %"P", i64 13
  store double %"d_r_thigh_y", double* %".543"
  %".545" = getelementptr inbounds double, double* %"P", i64 14
  store double %"P_RKneeSag_z", double* %".545"
  %".547" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".547"
  %".549" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".549"
  %".551" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".551"
  %".553" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".553"
  %".555" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RKneeSag_y", double* %".555"
  %".557" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".557"
  %".559" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RKneeSag_00", double* %".559"
  %".561" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".561"
  %".563" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RKneeSag_02", double* %".563"
  %".565" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".565"
  %".567" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".567"
  %".569" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".569"
  %".571" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RKneeSag_20", double* %".571"
  %".573" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".573"
  %".575" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RKneeSag_22", double* %".575"
  %".577" = getelementptr inbounds double, double* %"P", i64 15
  store double %"P_RAnkSag_x", double* %".577"
  %".579" = getelementptr inbounds double, double* %"P", i64 16
  store double %"d_r_thigh_y", double* %".579"
  %".581" = getelementptr inbounds double, double* %"P", i64 17
  store double %"P_RAnkSag_z", double* %".581"
  %".583" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".583"
  %".585" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".585"
  %".587" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".587"
  %".589" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".589"
  %".591" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".591"
  %".593" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".593"
  %".595" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".595"
  %".597" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".597"
  %".599" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".599"
  %".601" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".601"
  %".603" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".603"
  %".605" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".605"
  %".607" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".607"
  %".609" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".609"
  %".611" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".611"
  %".613" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_heel_x", double* %".613"
  %".615" = getelementptr inbounds double, double* %"P", i64 19
  store double %"d_r_thigh_y", double* %".615"
  %".617" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_heel_z", double* %".617"
  %".619" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".619"
  %".621" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".621"
  %".623" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".623"
  %".625" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".625"
  %".627" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".627"
  %".629" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".629"
  %".631" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".631"
  %".633" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".633"
  %".635" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".635"
  %".637" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".637"
  %".639" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".639"
  %".641" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".641"
  %".643" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".643"
  %".645" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".645"
  %".647" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".647"
  %".649" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_ball_x", double* %".649"
  %".651" = getelementptr inbounds double, double* %"P", i64 22
  store double %"d_r_thigh_y", double* %".651"
  %".653" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_ball_z", double* %".653"
  %".655" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".655"
  %".657" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".657"
  %".659" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".659"
  %".661" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".661"
  %".663" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".663"
  %".665" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".665"
  %".667" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".667"
  %".669" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".669"
  %".671" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".671"
  %".673" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".673"
  %".675" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".675"
  %".677" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".677"
  %".679" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".679"
  %".681" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".681"
  %".683" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".683"
  %".685" = getelementptr inbounds double, double* %"P", i64 24
  store double %"PT_r_sole_x", double* %".685"
  %".687" = getelementptr inbounds double, double* %"P", i64 25
  store double %"d_r_thigh_y", double* %".687"
  %".689" = getelementptr inbounds double, double* %"P", i64 26
  store double %"PT_r_sole_z", double* %".689"
  %".691" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".691"
  %".693" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".693"
  %".695" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".695"
  %".697" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".697"
  %".699" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".699"
  %".701" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".701"
  %".703" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".703"
  %".705" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".705"
  %".707" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".707"
  %".709" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".709"
  %".711" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".711"
  %".713" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".713"
  %".715" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".715"
  %".717" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".717"
  %".719" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".719"
  %".721" = getelementptr inbounds double, double* %"P", i64 27
  store double %"q_FB_T1", double* %".721"
  %".723" = getelementptr inbounds double, double* %"P", i64 28
  store double %"d_l_thigh_y", double* %".723"
  %".725" = getelementptr inbounds double, double* %"P", i64 29
  store double %"q_FB_T3", double* %".725"
  %".727" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".727"
  %".729" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".729"
  %".731" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".731"
  %".733" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".733"
  %".735" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LHipSag_y", double* %".735"
  %".737" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".737"
  %".739" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LHipSag_00", double* %".739"
  %".741" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".741"
  %".743" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LHipSag_02", double* %".743"
  %".745" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".745"
  %".747" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".747"
  %".749" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".749"
  %".751" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LHipSag_20", double* %".751"
  %".753" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".753"
  %".755" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LHipSag_22", double* %".755"
  %".757" = getelementptr inbounds double, double* %"P", i64 30
  store double %"P_LKneeSag_x", double* %".757"
  %".759" = getelementptr inbounds double, double* %"P", i64 31
  store double %"d_l_thigh_y", double* %".759"
  %".761" = getelementptr inbounds double, double* %"P", i64 32
  store double %"P_LKneeSag_z", double* %".761"
  %".763" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".763"
  %".765" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".765"
  %".767" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".767"
  %".769" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".769"
  %".771" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LKneeSag_y", double* %".771"
  %".773" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".773"
  %".775" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LKneeSag_00", double* %".775"
  %".777" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".777"
  %".779" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LKneeSag_02", double* %".779"
  %".781" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".781"
  %".783" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".783"
  %".785" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".785"
  %".787" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LKneeSag_20", double* %".787"
  %".789" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".789"
  %".791" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LKneeSag_22", double* %".791"
  %".793" = getelementptr inbounds double, double* %"P", i64 33
  store double %"P_LAnkSag_x", double* %".793"
  %".795" = getelementptr inbounds double, double* %"P", i64 34
  store double %"d_l_thigh_y", double* %".795"
  %".797" = getelementptr inbounds double, double* %"P", i64 35
  store double %"P_LAnkSag_z", double* %".797"
  %".799" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".799"
  %".801" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".801"
  %".803" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".803"
  %".805" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".805"
  %".807" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".807"
  %".809" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".809"
  %".811" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".811"
  %".813" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".813"
  %".815" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".815"
  %".817" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".817"
  %".819" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".819"
  %".821" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".821"
  %".823" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".823"
  %".825" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".825"
  %".827" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".827"
  %".829" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_heel_x", double* %".829"
  %".831" = getelementptr inbounds double, double* %"P", i64 37
  store double %"d_l_thigh_y", double* %".831"
  %".833" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_heel_z", double* %".833"
  %".835" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".835"
  %".837" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".837"
  %".839" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".839"
  %".841" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".841"
  %".843" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".843"
  %".845" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".845"
  %".847" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".847"
  %".849" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".849"
  %".851" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".851"
  %".853" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".853"
  %".855" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".855"
  %".857" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".857"
  %".859" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".859"
  %".861" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".861"
  %".863" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".863"
  %".865" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_ball_x", double* %".865"
  %".867" = getelementptr inbounds double, double* %"P", i64 40
  store double %"d_l_thigh_y", double* %".867"
  %".869" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_ball_z", double* %".869"
  %".871" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".871"
  %".873" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".873"
  %".875" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".875"
  %".877" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".877"
  %".879" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".879"
  %".881" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".881"
  %".883" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".883"
  %".885" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".885"
  %".887" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".887"
  %".889" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".889"
  %".891" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".891"
  %".893" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".893"
  %".895" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".895"
  %".897" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".897"
  %".899" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".899"
  %".901" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_x", double* %".901"
  %".903" = getelementptr inbounds double, double* %"P", i64 43
  store double %"d_l_thigh_y", double* %".903"
  %".905" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_z", double* %".905"
  %".907" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".907"
  %".909" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".909"
  %".911" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".911"
  %".913" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".913"
  %".915" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".915"
  %".917" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".917"
  %".919" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".919"
  %".921" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".921"
  %".923" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".923"
  %".925" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".925"
  %".927" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".927"
  %".929" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".929"
  %".931" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".931"
  %".933" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".933"
  %".935" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".935"
  ret void
}
