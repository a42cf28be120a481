; ModuleID = "mbs_coman_skywalker_ropes_point_kinematics_391fc993c0cebf67"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_skywalker_ropes_point_kinematics_391fc993c0cebf67"(double* noalias %"q", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM") noinline nounwind
{
entry:
  %".9" = getelementptr inbounds double, double* %"q", i64 4
  %".10" = load double, double* %".9"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".10")
  %".12" = getelementptr inbounds double, double* %"q", i64 5
  %".13" = load double, double* %".12"
  %"C_FB_R3" = call double @"llvm.cos.f64"(double %".13")
  %"W_FB_R3_00" = fmul double %"C_FB_R2", %"C_FB_R3"
  %".16" = getelementptr inbounds double, double* %"q", i64 6
  %".17" = load double, double* %".16"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".17")
  %".19" = fmul double %"C_RHipSag", %"W_FB_R3_00"
  %".20" = getelementptr inbounds double, double* %"q", i64 4
  %".21" = load double, double* %".20"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".21")
  %".23" = getelementptr inbounds double, double* %"q", i64 6
  %".24" = load double, double* %".23"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".24")
  %".26" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".19", %".26"
  %".28" = fmul double %"C_RHipSag", %"S_FB_R2"
  %".29" = fmul double %"S_RHipSag", %"W_FB_R3_00"
  %"W_RHipSag_02" = fadd double %".28", %".29"
  %".31" = getelementptr inbounds double, double* %"q", i64 7
  %".32" = load double, double* %".31"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".32")
  %".34" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".35" = getelementptr inbounds double, double* %"q", i64 7
  %".36" = load double, double* %".35"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".36")
  %".38" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".34", %".38"
  %".40" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".41" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".40", %".41"
  %".43" = getelementptr inbounds double, double* %"q", i64 8
  %".44" = load double, double* %".43"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".44")
  %".46" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".47" = getelementptr inbounds double, double* %"q", i64 8
  %".48" = load double, double* %".47"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".48")
  %".50" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".46", %".50"
  %".52" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".53" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".52", %".53"
  %".55" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".56" = getelementptr inbounds double, double* %"q", i64 5
  %".57" = load double, double* %".56"
  %"S_FB_R3" = call double @"llvm.sin.f64"(double %".57")
  %"W_FB_R3_01" = fmul double %".55", %"S_FB_R3"
  %".60" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".60"
  %".62" = getelementptr inbounds double, double* %"params", i64 14
  %"d_RHipMot_y" = load double, double* %".62"
  %".64" = fmul double %"W_FB_R3_01", %"d_RHipMot_y"
  %"P_RHipSag_x" = fadd double %"q_FB_T1", %".64"
  %".66" = getelementptr inbounds double, double* %"params", i64 27
  %"d_RThighUpLeg_y" = load double, double* %".66"
  %".68" = fmul double %"W_FB_R3_01", %"d_RThighUpLeg_y"
  %".69" = fadd double %"P_RHipSag_x", %".68"
  %".70" = getelementptr inbounds double, double* %"params", i64 54
  %"d_RLowLeg_z" = load double, double* %".70"
  %".72" = getelementptr inbounds double, double* %"params", i64 41
  %"d_RThighLowLeg_z" = load double, double* %".72"
  %".74" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".75" = fmul double %"W_RHipSag_02", %".74"
  %"P_RKneeSag_x" = fadd double %".69", %".75"
  %".77" = getelementptr inbounds double, double* %"params", i64 67
  %"d_RFootmot_z" = load double, double* %".77"
  %".79" = fmul double %"W_RKneeSag_02", %"d_RFootmot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".79"
  %".81" = getelementptr inbounds double, double* %"params", i64 351
  %"dpt_r_heel_x" = load double, double* %".81"
  %".83" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %".84" = fadd double %"P_RAnkSag_x", %".83"
  %".85" = getelementptr inbounds double, double* %"params", i64 353
  %"dpt_r_heel_z" = load double, double* %".85"
  %".87" = fmul double %"W_RAnkSag_02", %"dpt_r_heel_z"
  %"PT_r_heel_x" = fadd double %".84", %".87"
  %".89" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".90" = getelementptr inbounds double, double* %"q", i64 3
  %".91" = load double, double* %".90"
  %"S_FB_R1" = call double @"llvm.sin.f64"(double %".91")
  %"W_FB_R2_12" = fmul double %".89", %"S_FB_R1"
  %"W_FB_R2_10" = fmul double %"S_FB_R1", %"S_FB_R2"
  %".95" = getelementptr inbounds double, double* %"q", i64 3
  %".96" = load double, double* %".95"
  %"C_FB_R1" = call double @"llvm.cos.f64"(double %".96")
  %".98" = fmul double %"C_FB_R1", %"S_FB_R3"
  %".99" = fmul double %"C_FB_R3", %"W_FB_R2_10"
  %"W_FB_R3_10" = fadd double %".98", %".99"
  %".101" = fmul double %"C_RHipSag", %"W_FB_R3_10"
  %".102" = fmul double %"S_RHipSag", %"W_FB_R2_12"
  %"W_RHipSag_10" = fsub double %".101", %".102"
  %".104" = fmul double %"C_RHipSag", %"W_FB_R2_12"
  %".105" = fmul double %"S_RHipSag", %"W_FB_R3_10"
  %"W_RHipSag_12" = fadd double %".104", %".105"
  %".107" = fmul double %"C_RKneeSag", %"W_RHipSag_10"
  %".108" = fmul double %"S_RKneeSag", %"W_RHipSag_12"
  %"W_RKneeSag_10" = fsub double %".107", %".108"
  %".110" = fmul double %"C_RKneeSag", %"W_RHipSag_12"
  %".111" = fmul double %"S_RKneeSag", %"W_RHipSag_10"
  %"W_RKneeSag_12" = fadd double %".110", %".111"
  %".113" = fmul double %"C_RAnkSag", %"W_RKneeSag_10"
  %".114" = fmul double %"S_RAnkSag", %"W_RKneeSag_12"
  %"W_RAnkSag_10" = fsub double %".113", %".114"
  %".116" = fmul double %"C_RAnkSag", %"W_RKneeSag_12"
  %".117" = fmul double %"S_RAnkSag", %"W_RKneeSag_10"
  %"W_RAnkSag_12" = fadd double %".116", %".117"
  %".119" = fmul double %"C_FB_R1", %"C_FB_R3"
  %".120" = fmul double %"S_FB_R3", %"W_FB_R2_10"
  %"W_FB_R3_11" = fsub double %".119", %".120"
  %".122" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T2" = load double, double* %".122"
  %".124" = fmul double %"W_FB_R3_11", %"d_RHipMot_y"
  %"P_RHipSag_y" = fadd double %"q_FB_T2", %".124"
  %".126" = fmul double %"W_FB_R3_11", %"d_RThighUpLeg_y"
  %".127" = fadd double %"P_RHipSag_y", %".126"
  %".128" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".129" = fmul double %"W_RHipSag_12", %".128"
  %"P_RKneeSag_y" = fadd double %".127", %".129"
  %".131" = fmul double %"W_RKneeSag_12", %"d_RFootmot_z"
  %"P_RAnkSag_y" = fadd double %"P_RKneeSag_y", %".131"
  %".133" = fmul double %"W_RAnkSag_10", %"dpt_r_heel_x"
  %".134" = fadd double %"P_RAnkSag_y", %".133"
  %".135" = fmul double %"W_RAnkSag_12", %"dpt_r_heel_z"
  %"PT_r_heel_y" = fadd double %".134", %".135"
  %"W_FB_R2_22" = fmul double %"C_FB_R1", %"C_FB_R2"
  %".138" = fsub double 0x8000000000000000, %"C_FB_R1"
  %"W_FB_R2_20" = fmul double %".138", %"S_FB_R2"
  %".140" = fmul double %"C_FB_R3", %"W_FB_R2_20"
  %".141" = fmul double %"S_FB_R1", %"S_FB_R3"
  %"W_FB_R3_20" = fadd double %".140", %".141"
  %".143" = fmul double %"C_RHipSag", %"W_FB_R3_20"
  %".144" = fmul double %"S_RHipSag", %"W_FB_R2_22"
  %"W_RHipSag_20" = fsub double %".143", %".144"
  %".146" = fmul double %"C_RHipSag", %"W_FB_R2_22"
  %".147" = fmul double %"S_RHipSag", %"W_FB_R3_20"
  %"W_RHipSag_22" = fadd double %".146", %".147"
  %".149" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".150" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".149", %".150"
  %".152" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".153" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".152", %".153"
  %".155" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".156" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".155", %".156"
  %".158" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".159" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".158", %".159"
  %".161" = fmul double %"C_FB_R3", %"S_FB_R1"
  %".162" = fmul double %"S_FB_R3", %"W_FB_R2_20"
  %"W_FB_R3_21" = fsub double %".161", %".162"
  %".164" = getelementptr inbounds double, double* %"q", i64 2
  %"q_FB_T3" = load double, double* %".164"
  %".166" = fmul double %"W_FB_R3_21", %"d_RHipMot_y"
  %"P_RHipSag_z" = fadd double %"q_FB_T3", %".166"
  %".168" = fmul double %"W_FB_R3_21", %"d_RThighUpLeg_y"
  %".169" = fadd double %"P_RHipSag_z", %".168"
  %".170" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".171" = fmul double %"W_RHipSag_22", %".170"
  %"P_RKneeSag_z" = fadd double %".169", %".171"
  %".173" = fmul double %"W_RKneeSag_22", %"d_RFootmot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".173"
  %".175" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %".176" = fadd double %"P_RAnkSag_z", %".175"
  %".177" = fmul double %"W_RAnkSag_22", %"dpt_r_heel_z"
  %"PT_r_heel_z" = fadd double %".176", %".177"
  %".179" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_FB_R1" = load double, double* %".179"
  %"OMp_FB_R2_x" = fmul double %"C_FB_R2", %"qd_FB_R1"
  %".182" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_FB_R2" = load double, double* %".182"
  %".184" = fmul double %"C_FB_R3", %"qd_FB_R2"
  %".185" = fmul double %"OMp_FB_R2_x", %"S_FB_R3"
  %"OMp_FB_R3_y" = fsub double %".184", %".185"
  %".187" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_RHipSag" = load double, double* %".187"
  %"OM_RHipSag_y" = fadd double %"OMp_FB_R3_y", %"qd_RHipSag"
  %".190" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_RKneeSag" = load double, double* %".190"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".193" = fmul double %"C_FB_R3", %"OMp_FB_R2_x"
  %".194" = fmul double %"S_FB_R3", %"qd_FB_R2"
  %"OMp_FB_R3_x" = fadd double %".193", %".194"
  %"OMp_FB_R2_z" = fmul double %"S_FB_R2", %"qd_FB_R1"
  %".197" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_FB_R3" = load double, double* %".197"
  %"OM_FB_R3_z" = fadd double %"OMp_FB_R2_z", %"qd_FB_R3"
  %".200" = fmul double %"C_RHipSag", %"OMp_FB_R3_x"
  %".201" = fmul double %"OM_FB_R3_z", %"S_RHipSag"
  %"OMp_RHipSag_x" = fsub double %".200", %".201"
  %".203" = fmul double %"C_RHipSag", %"OM_FB_R3_z"
  %".204" = fmul double %"OMp_FB_R3_x", %"S_RHipSag"
  %"OMp_RHipSag_z" = fadd double %".203", %".204"
  %".206" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_T3" = load double, double* %".206"
  %".208" = fmul double %"C_FB_R1", %"qd_FB_T3"
  %".209" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T2" = load double, double* %".209"
  %".211" = fmul double %"S_FB_R1", %"qd_FB_T2"
  %"V_FB_R1_z" = fsub double %".208", %".211"
  %".213" = fmul double %"C_FB_R2", %"V_FB_R1_z"
  %".214" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".214"
  %".216" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".213", %".216"
  %".218" = fmul double %"C_FB_R1", %"qd_FB_T2"
  %".219" = fmul double %"S_FB_R1", %"qd_FB_T3"
  %"V_FB_R1_y" = fadd double %".218", %".219"
  %".221" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".222" = fmul double %"S_FB_R2", %"V_FB_R1_z"
  %"V_FB_R2_x" = fsub double %".221", %".222"
  %".224" = fmul double %"C_FB_R3", %"V_FB_R2_x"
  %".225" = fmul double %"S_FB_R3", %"V_FB_R1_y"
  %"V_FB_R3_x" = fadd double %".224", %".225"
  %".227" = fmul double %"OM_FB_R3_z", %"d_RHipMot_y"
  %".228" = fsub double %"V_FB_R3_x", %".227"
  %".229" = fmul double %"C_RHipSag", %".228"
  %".230" = fmul double %"OMp_FB_R3_x", %"d_RHipMot_y"
  %".231" = fadd double %"V_FB_R2_z", %".230"
  %".232" = fmul double %"S_RHipSag", %".231"
  %"V_RHipSag_x" = fsub double %".229", %".232"
  %".234" = fmul double %"OMp_FB_R3_x", %"d_RHipMot_y"
  %".235" = fadd double %"V_FB_R2_z", %".234"
  %".236" = fmul double %"C_RHipSag", %".235"
  %".237" = fmul double %"OM_FB_R3_z", %"d_RHipMot_y"
  %".238" = fsub double %"V_FB_R3_x", %".237"
  %".239" = fmul double %"S_RHipSag", %".238"
  %"V_RHipSag_z" = fadd double %".236", %".239"
  %".241" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".242" = fmul double %"OM_RHipSag_y", %".241"
  %".243" = fadd double %"V_RHipSag_x", %".242"
  %".244" = fmul double %"OMp_RHipSag_z", %"d_RThighUpLeg_y"
  %".245" = fsub double %".243", %".244"
  %".246" = fmul double %"C_RKneeSag", %".245"
  %".247" = fmul double %"OMp_RHipSag_x", %"d_RThighUpLeg_y"
  %".248" = fadd double %"V_RHipSag_z", %".247"
  %".249" = fmul double %"S_RKneeSag", %".248"
  %"V_RKneeSag_x" = fsub double %".246", %".249"
  %".251" = fmul double %"OMp_RHipSag_x", %"d_RThighUpLeg_y"
  %".252" = fadd double %"V_RHipSag_z", %".251"
  %".253" = fmul double %"C_RKneeSag", %".252"
  %".254" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".255" = fmul double %"OM_RHipSag_y", %".254"
  %".256" = fadd double %"V_RHipSag_x", %".255"
  %".257" = fmul double %"OMp_RHipSag_z", %"d_RThighUpLeg_y"
  %".258" = fsub double %".256", %".257"
  %".259" = fmul double %"S_RKneeSag", %".258"
  %"V_RKneeSag_z" = fadd double %".253", %".259"
  %".261" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".262" = fadd double %"V_RKneeSag_x", %".261"
  %".263" = fmul double %"C_RAnkSag", %".262"
  %".264" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".263", %".264"
  %".266" = fmul double %"C_RKneeSag", %"OMp_RHipSag_x"
  %".267" = fmul double %"OMp_RHipSag_z", %"S_RKneeSag"
  %"OMp_RKneeSag_x" = fsub double %".266", %".267"
  %".269" = fmul double %"C_FB_R3", %"V_FB_R1_y"
  %".270" = fmul double %"S_FB_R3", %"V_FB_R2_x"
  %"V_FB_R3_y" = fsub double %".269", %".270"
  %".272" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".273" = fmul double %"OMp_RHipSag_x", %".272"
  %"V_RKneeSag_y" = fsub double %"V_FB_R3_y", %".273"
  %".275" = fmul double %"OMp_RKneeSag_x", %"d_RFootmot_z"
  %"V_RAnkSag_y" = fsub double %"V_RKneeSag_y", %".275"
  %".277" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".278" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".279" = fadd double %"V_RKneeSag_x", %".278"
  %".280" = fmul double %"S_RAnkSag", %".279"
  %"V_RAnkSag_z" = fadd double %".277", %".280"
  %".282" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_RAnkSag" = load double, double* %".282"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WD_r_heel_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_heel_z"
  %".286" = fmul double %"C_RKneeSag", %"OMp_RHipSag_z"
  %".287" = fmul double %"OMp_RHipSag_x", %"S_RKneeSag"
  %"OMp_RKneeSag_z" = fadd double %".286", %".287"
  %".289" = fmul double %"C_RAnkSag", %"OMp_RKneeSag_x"
  %".290" = fmul double %"OMp_RKneeSag_z", %"S_RAnkSag"
  %"OMp_RAnkSag_x" = fsub double %".289", %".290"
  %".292" = fmul double %"C_RAnkSag", %"OMp_RKneeSag_z"
  %".293" = fmul double %"OMp_RKneeSag_x", %"S_RAnkSag"
  %"OMp_RAnkSag_z" = fadd double %".292", %".293"
  %".295" = fmul double %"OMp_RAnkSag_z", %"dpt_r_heel_x"
  %".296" = fmul double %"OMp_RAnkSag_x", %"dpt_r_heel_z"
  %"WD_r_heel_y" = fsub double %".295", %".296"
  %".298" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".298", %"dpt_r_heel_x"
  %".300" = fadd double %"V_RAnkSag_y", %"WD_r_heel_y"
  %".301" = fmul double %"W_FB_R3_01", %".300"
  %".302" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".303" = fmul double %"W_RAnkSag_00", %".302"
  %".304" = fadd double %".301", %".303"
  %".305" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".306" = fmul double %"W_RAnkSag_02", %".305"
  %"V_0" = fadd double %".304", %".306"
  %".308" = fadd double %"V_RAnkSag_y", %"WD_r_heel_y"
  %".309" = fmul double %"W_FB_R3_11", %".308"
  %".310" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".311" = fmul double %"W_RAnkSag_10", %".310"
  %".312" = fadd double %".309", %".311"
  %".313" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".314" = fmul double %"W_RAnkSag_12", %".313"
  %"V_1" = fadd double %".312", %".314"
  %".316" = fadd double %"V_RAnkSag_y", %"WD_r_heel_y"
  %".317" = fmul double %"W_FB_R3_21", %".316"
  %".318" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".319" = fmul double %"W_RAnkSag_20", %".318"
  %".320" = fadd double %".317", %".319"
  %".321" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".322" = fmul double %"W_RAnkSag_22", %".321"
  %"V_2" = fadd double %".320", %".322"
  %".324" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".325" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".326" = fadd double %".324", %".325"
  %".327" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0" = fadd double %".326", %".327"
  %".329" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".330" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".331" = fadd double %".329", %".330"
  %".332" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1" = fadd double %".331", %".332"
  %".334" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".335" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".336" = fadd double %".334", %".335"
  %".337" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2" = fadd double %".336", %".337"
  %".339" = getelementptr inbounds double, double* %"params", i64 354
  %"dpt_r_ball_x" = load double, double* %".339"
  %".341" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %".342" = fadd double %"P_RAnkSag_x", %".341"
  %".343" = getelementptr inbounds double, double* %"params", i64 356
  %"dpt_r_ball_z" = load double, double* %".343"
  %".345" = fmul double %"W_RAnkSag_02", %"dpt_r_ball_z"
  %"PT_r_ball_x" = fadd double %".342", %".345"
  %".347" = fmul double %"W_RAnkSag_10", %"dpt_r_ball_x"
  %".348" = fadd double %"P_RAnkSag_y", %".347"
  %".349" = fmul double %"W_RAnkSag_12", %"dpt_r_ball_z"
  %"PT_r_ball_y" = fadd double %".348", %".349"
  %".351" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %".352" = fadd double %"P_RAnkSag_z", %".351"
  %".353" = fmul double %"W_RAnkSag_22", %"dpt_r_ball_z"
  %"PT_r_ball_z" = fadd double %".352", %".353"
  %"WD_r_ball_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_ball_z"
  %".356" = fmul double %"OMp_RAnkSag_z", %"dpt_r_ball_x"
  %".357" = fmul double %"OMp_RAnkSag_x", %"dpt_r_ball_z"
  %"WD_r_ball_y" = fsub double %".356", %".357"
  %".359" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".359", %"dpt_r_ball_x"
  %".361" = fadd double %"V_RAnkSag_y", %"WD_r_ball_y"
  %".362" = fmul double %"W_FB_R3_01", %".361"
  %".363" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".364" = fmul double %"W_RAnkSag_00", %".363"
  %".365" = fadd double %".362", %".364"
  %".366" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".367" = fmul double %"W_RAnkSag_02", %".366"
  %"V_0_2" = fadd double %".365", %".367"
  %".369" = fadd double %"V_RAnkSag_y", %"WD_r_ball_y"
  %".370" = fmul double %"W_FB_R3_11", %".369"
  %".371" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".372" = fmul double %"W_RAnkSag_10", %".371"
  %".373" = fadd double %".370", %".372"
  %".374" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".375" = fmul double %"W_RAnkSag_12", %".374"
  %"V_1_2" = fadd double %".373", %".375"
  %".377" = fadd double %"V_RAnkSag_y", %"WD_r_ball_y"
  %".378" = fmul double %"W_FB_R3_21", %".377"
  %".379" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".380" = fmul double %"W_RAnkSag_20", %".379"
  %".381" = fadd double %".378", %".380"
  %".382" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".383" = fmul double %"W_RAnkSag_22", %".382"
  %"V_2_2" = fadd double %".381", %".383"
  %".385" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".386" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".387" = fadd double %".385", %".386"
  %".388" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_2" = fadd double %".387", %".388"
  %".390" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".391" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".392" = fadd double %".390", %".391"
  %".393" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_2" = fadd double %".392", %".393"
  %".395" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".396" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".397" = fadd double %".395", %".396"
  %".398" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_2" = fadd double %".397", %".398"
  %".400" = getelementptr inbounds double, double* %"params", i64 358
  %"dpt_r_sole_front_left_y" = load double, double* %".400"
  %".402" = fmul double %"W_FB_R3_01", %"dpt_r_sole_front_left_y"
  %".403" = fadd double %"P_RAnkSag_x", %".402"
  %".404" = getelementptr inbounds double, double* %"params", i64 357
  %"dpt_r_sole_front_left_x" = load double, double* %".404"
  %".406" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_left_x"
  %".407" = fadd double %".403", %".406"
  %".408" = getelementptr inbounds double, double* %"params", i64 359
  %"dpt_r_sole_front_left_z" = load double, double* %".408"
  %".410" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_x" = fadd double %".407", %".410"
  %".412" = fmul double %"W_FB_R3_11", %"dpt_r_sole_front_left_y"
  %".413" = fadd double %"P_RAnkSag_y", %".412"
  %".414" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_front_left_x"
  %".415" = fadd double %".413", %".414"
  %".416" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_y" = fadd double %".415", %".416"
  %".418" = fmul double %"W_FB_R3_21", %"dpt_r_sole_front_left_y"
  %".419" = fadd double %"P_RAnkSag_z", %".418"
  %".420" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_left_x"
  %".421" = fadd double %".419", %".420"
  %".422" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_z" = fadd double %".421", %".422"
  %".424" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_z"
  %".425" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_left_y"
  %"WD_r_sole_front_left_x" = fsub double %".424", %".425"
  %".427" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_left_x"
  %".428" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_left_z"
  %"WD_r_sole_front_left_y" = fsub double %".427", %".428"
  %".430" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_left_y"
  %".431" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_x"
  %"WD_r_sole_front_left_z" = fsub double %".430", %".431"
  %".433" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_left_y"
  %".434" = fmul double %"W_FB_R3_01", %".433"
  %".435" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".436" = fmul double %"W_RAnkSag_00", %".435"
  %".437" = fadd double %".434", %".436"
  %".438" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".439" = fmul double %"W_RAnkSag_02", %".438"
  %"V_0_3" = fadd double %".437", %".439"
  %".441" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_left_y"
  %".442" = fmul double %"W_FB_R3_11", %".441"
  %".443" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".444" = fmul double %"W_RAnkSag_10", %".443"
  %".445" = fadd double %".442", %".444"
  %".446" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".447" = fmul double %"W_RAnkSag_12", %".446"
  %"V_1_3" = fadd double %".445", %".447"
  %".449" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_left_y"
  %".450" = fmul double %"W_FB_R3_21", %".449"
  %".451" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".452" = fmul double %"W_RAnkSag_20", %".451"
  %".453" = fadd double %".450", %".452"
  %".454" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".455" = fmul double %"W_RAnkSag_22", %".454"
  %"V_2_3" = fadd double %".453", %".455"
  %".457" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".458" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".459" = fadd double %".457", %".458"
  %".460" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_3" = fadd double %".459", %".460"
  %".462" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".463" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".464" = fadd double %".462", %".463"
  %".465" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_3" = fadd double %".464", %".465"
  %".467" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".468" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".469" = fadd double %".467", %".468"
  %".470" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_3" = fadd double %".469", %".470"
  %".472" = getelementptr inbounds double, double* %"params", i64 361
  %"dpt_r_sole_front_right_y" = load double, double* %".472"
  %".474" = fmul double %"W_FB_R3_01", %"dpt_r_sole_front_right_y"
  %".475" = fadd double %"P_RAnkSag_x", %".474"
  %".476" = getelementptr inbounds double, double* %"params", i64 360
  %"dpt_r_sole_front_right_x" = load double, double* %".476"
  %".478" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_right_x"
  %".479" = fadd double %".475", %".478"
  %".480" = getelementptr inbounds double, double* %"params", i64 362
  %"dpt_r_sole_front_right_z" = load double, double* %".480"
  %".482" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_x" = fadd double %".479", %".482"
  %".484" = fmul double %"W_FB_R3_11", %"dpt_r_sole_front_right_y"
  %".485" = fadd double %"P_RAnkSag_y", %".484"
  %".486" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_front_right_x"
  %".487" = fadd double %".485", %".486"
  %".488" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_y" = fadd double %".487", %".488"
  %".490" = fmul double %"W_FB_R3_21", %"dpt_r_sole_front_right_y"
  %".491" = fadd double %"P_RAnkSag_z", %".490"
  %".492" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_right_x"
  %".493" = fadd double %".491", %".492"
  %".494" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_z" = fadd double %".493", %".494"
  %".496" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_z"
  %".497" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_right_y"
  %"WD_r_sole_front_right_x" = fsub double %".496", %".497"
  %".499" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_right_x"
  %".500" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_right_z"
  %"WD_r_sole_front_right_y" = fsub double %".499", %".500"
  %".502" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_right_y"
  %".503" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_x"
  %"WD_r_sole_front_right_z" = fsub double %".502", %".503"
  %".505" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_right_y"
  %".506" = fmul double %"W_FB_R3_01", %".505"
  %".507" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".508" = fmul double %"W_RAnkSag_00", %".507"
  %".509" = fadd double %".506", %".508"
  %".510" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".511" = fmul double %"W_RAnkSag_02", %".510"
  %"V_0_4" = fadd double %".509", %".511"
  %".513" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_right_y"
  %".514" = fmul double %"W_FB_R3_11", %".513"
  %".515" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".516" = fmul double %"W_RAnkSag_10", %".515"
  %".517" = fadd double %".514", %".516"
  %".518" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".519" = fmul double %"W_RAnkSag_12", %".518"
  %"V_1_4" = fadd double %".517", %".519"
  %".521" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_right_y"
  %".522" = fmul double %"W_FB_R3_21", %".521"
  %".523" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".524" = fmul double %"W_RAnkSag_20", %".523"
  %".525" = fadd double %".522", %".524"
  %".526" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".527" = fmul double %"W_RAnkSag_22", %".526"
  %"V_2_4" = fadd double %".525", %".527"
  %".529" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".530" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".531" = fadd double %".529", %".530"
  %".532" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_4" = fadd double %".531", %".532"
  %".534" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".535" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".536" = fadd double %".534", %".535"
  %".537" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_4" = fadd double %".536", %".537"
  %".539" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".540" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".541" = fadd double %".539", %".540"
  %".542" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_4" = fadd double %".541", %".542"
  %".544" = getelementptr inbounds double, double* %"params", i64 364
  %"dpt_r_sole_back_left_y" = load double, double* %".544"
  %".546" = fmul double %"W_FB_R3_01", %"dpt_r_sole_back_left_y"
  %".547" = fadd double %"P_RAnkSag_x", %".546"
  %".548" = getelementptr inbounds double, double* %"params", i64 363
  %"dpt_r_sole_back_left_x" = load double, double* %".548"
  %".550" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_left_x"
  %".551" = fadd double %".547", %".550"
  %".552" = getelementptr inbounds double, double* %"params", i64 365
  %"dpt_r_sole_back_left_z" = load double, double* %".552"
  %".554" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_x" = fadd double %".551", %".554"
  %".556" = fmul double %"W_FB_R3_11", %"dpt_r_sole_back_left_y"
  %".557" = fadd double %"P_RAnkSag_y", %".556"
  %".558" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_back_left_x"
  %".559" = fadd double %".557", %".558"
  %".560" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_y" = fadd double %".559", %".560"
  %".562" = fmul double %"W_FB_R3_21", %"dpt_r_sole_back_left_y"
  %".563" = fadd double %"P_RAnkSag_z", %".562"
  %".564" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_left_x"
  %".565" = fadd double %".563", %".564"
  %".566" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_z" = fadd double %".565", %".566"
  %".568" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_z"
  %".569" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_left_y"
  %"WD_r_sole_back_left_x" = fsub double %".568", %".569"
  %".571" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_left_x"
  %".572" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_left_z"
  %"WD_r_sole_back_left_y" = fsub double %".571", %".572"
  %".574" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_left_y"
  %".575" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_x"
  %"WD_r_sole_back_left_z" = fsub double %".574", %".575"
  %".577" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_left_y"
  %".578" = fmul double %"W_FB_R3_01", %".577"
  %".579" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".580" = fmul double %"W_RAnkSag_00", %".579"
  %".581" = fadd double %".578", %".580"
  %".582" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".583" = fmul double %"W_RAnkSag_02", %".582"
  %"V_0_5" = fadd double %".581", %".583"
  %".585" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_left_y"
  %".586" = fmul double %"W_FB_R3_11", %".585"
  %".587" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".588" = fmul double %"W_RAnkSag_10", %".587"
  %".589" = fadd double %".586", %".588"
  %".590" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".591" = fmul double %"W_RAnkSag_12", %".590"
  %"V_1_5" = fadd double %".589", %".591"
  %".593" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_left_y"
  %".594" = fmul double %"W_FB_R3_21", %".593"
  %".595" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".596" = fmul double %"W_RAnkSag_20", %".595"
  %".597" = fadd double %".594", %".596"
  %".598" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".599" = fmul double %"W_RAnkSag_22", %".598"
  %"V_2_5" = fadd double %".597", %".599"
  %".601" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".602" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".603" = fadd double %".601", %".602"
  %".604" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_5" = fadd double %".603", %".604"
  %".606" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".607" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".608" = fadd double %".606", %".607"
  %".609" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_5" = fadd double %".608", %".609"
  %".611" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".612" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".613" = fadd double %".611", %".612"
  %".614" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_5" = fadd double %".613", %".614"
  %".616" = getelementptr inbounds double, double* %"params", i64 367
  %"dpt_r_sole_back_right_y" = load double, double* %".616"
  %".618" = fmul double %"W_FB_R3_01", %"dpt_r_sole_back_right_y"
  %".619" = fadd double %"P_RAnkSag_x", %".618"
  %".620" = getelementptr inbounds double, double* %"params", i64 366
  %"dpt_r_sole_back_right_x" = load double, double* %".620"
  %".622" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_right_x"
  %".623" = fadd double %".619", %".622"
  %".624" = getelementptr inbounds double, double* %"params", i64 368
  %"dpt_r_sole_back_right_z" = load double, double* %".624"
  %".626" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_x" = fadd double %".623", %".626"
  %".628" = fmul double %"W_FB_R3_11", %"dpt_r_sole_back_right_y"
  %".629" = fadd double %"P_RAnkSag_y", %".628"
  %".630" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_back_right_x"
  %".631" = fadd double %".629", %".630"
  %".632" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_y" = fadd double %".631", %".632"
  %".634" = fmul double %"W_FB_R3_21", %"dpt_r_sole_back_right_y"
  %".635" = fadd double %"P_RAnkSag_z", %".634"
  %".636" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_right_x"
  %".637" = fadd double %".635", %".636"
  %".638" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_z" = fadd double %".637", %".638"
  %".640" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_z"
  %".641" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_right_y"
  %"WD_r_sole_back_right_x" = fsub double %".640", %".641"
  %".643" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_right_x"
  %".644" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_right_z"
  %"WD_r_sole_back_right_y" = fsub double %".643", %".644"
  %".646" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_right_y"
  %".647" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_x"
  %"WD_r_sole_back_right_z" = fsub double %".646", %".647"
  %".649" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_right_y"
  %".650" = fmul double %"W_FB_R3_01", %".649"
  %".651" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".652" = fmul double %"W_RAnkSag_00", %".651"
  %".653" = fadd double %".650", %".652"
  %".654" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".655" = fmul double %"W_RAnkSag_02", %".654"
  %"V_0_6" = fadd double %".653", %".655"
  %".657" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_right_y"
  %".658" = fmul double %"W_FB_R3_11", %".657"
  %".659" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".660" = fmul double %"W_RAnkSag_10", %".659"
  %".661" = fadd double %".658", %".660"
  %".662" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".663" = fmul double %"W_RAnkSag_12", %".662"
  %"V_1_6" = fadd double %".661", %".663"
  %".665" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_right_y"
  %".666" = fmul double %"W_FB_R3_21", %".665"
  %".667" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".668" = fmul double %"W_RAnkSag_20", %".667"
  %".669" = fadd double %".666", %".668"
  %".670" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".671" = fmul double %"W_RAnkSag_22", %".670"
  %"V_2_6" = fadd double %".669", %".671"
  %".673" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".674" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".675" = fadd double %".673", %".674"
  %".676" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_6" = fadd double %".675", %".676"
  %".678" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".679" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".680" = fadd double %".678", %".679"
  %".681" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_6" = fadd double %".680", %".681"
  %".683" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".684" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".685" = fadd double %".683", %".684"
  %".686" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_6" = fadd double %".685", %".686"
  %".688" = getelementptr inbounds double, double* %"params", i64 371
  %"dpt_r_sole_z" = load double, double* %".688"
  %".690" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_z"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".690"
  %".692" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_z"
  %"PT_r_sole_y" = fadd double %"P_RAnkSag_y", %".692"
  %".694" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_z"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".694"
  %"WD_r_sole_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_z"
  %".697" = fsub double 0x8000000000000000, %"OMp_RAnkSag_x"
  %"WD_r_sole_y" = fmul double %".697", %"dpt_r_sole_z"
  %".699" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".700" = fadd double %"V_RAnkSag_y", %"WD_r_sole_y"
  %".701" = fmul double %"W_FB_R3_01", %".700"
  %".702" = fadd double %".699", %".701"
  %".703" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".704" = fmul double %"W_RAnkSag_00", %".703"
  %"V_0_7" = fadd double %".702", %".704"
  %".706" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_12"
  %".707" = fadd double %"V_RAnkSag_y", %"WD_r_sole_y"
  %".708" = fmul double %"W_FB_R3_11", %".707"
  %".709" = fadd double %".706", %".708"
  %".710" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".711" = fmul double %"W_RAnkSag_10", %".710"
  %"V_1_7" = fadd double %".709", %".711"
  %".713" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".714" = fadd double %"V_RAnkSag_y", %"WD_r_sole_y"
  %".715" = fmul double %"W_FB_R3_21", %".714"
  %".716" = fadd double %".713", %".715"
  %".717" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".718" = fmul double %"W_RAnkSag_20", %".717"
  %"V_2_7" = fadd double %".716", %".718"
  %".720" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".721" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".722" = fadd double %".720", %".721"
  %".723" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_7" = fadd double %".722", %".723"
  %".725" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".726" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".727" = fadd double %".725", %".726"
  %".728" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_7" = fadd double %".727", %".728"
  %".730" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".731" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".732" = fadd double %".730", %".731"
  %".733" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_7" = fadd double %".732", %".733"
  %".735" = getelementptr inbounds double, double* %"params", i64 374
  %"dpt_r_leg_ft_z" = load double, double* %".735"
  %".737" = fmul double %"W_RAnkSag_02", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_x" = fadd double %"P_RAnkSag_x", %".737"
  %".739" = fmul double %"W_RAnkSag_12", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_y" = fadd double %"P_RAnkSag_y", %".739"
  %".741" = fmul double %"W_RAnkSag_22", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_z" = fadd double %"P_RAnkSag_z", %".741"
  %"WD_r_leg_ft_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_leg_ft_z"
  %".744" = fsub double 0x8000000000000000, %"OMp_RAnkSag_x"
  %"WD_r_leg_ft_y" = fmul double %".744", %"dpt_r_leg_ft_z"
  %".746" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".747" = fadd double %"V_RAnkSag_y", %"WD_r_leg_ft_y"
  %".748" = fmul double %"W_FB_R3_01", %".747"
  %".749" = fadd double %".746", %".748"
  %".750" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".751" = fmul double %"W_RAnkSag_00", %".750"
  %"V_0_8" = fadd double %".749", %".751"
  %".753" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_12"
  %".754" = fadd double %"V_RAnkSag_y", %"WD_r_leg_ft_y"
  %".755" = fmul double %"W_FB_R3_11", %".754"
  %".756" = fadd double %".753", %".755"
  %".757" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".758" = fmul double %"W_RAnkSag_10", %".757"
  %"V_1_8" = fadd double %".756", %".758"
  %".760" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".761" = fadd double %"V_RAnkSag_y", %"WD_r_leg_ft_y"
  %".762" = fmul double %"W_FB_R3_21", %".761"
  %".763" = fadd double %".760", %".762"
  %".764" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".765" = fmul double %"W_RAnkSag_20", %".764"
  %"V_2_8" = fadd double %".763", %".765"
  %".767" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".768" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".769" = fadd double %".767", %".768"
  %".770" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_8" = fadd double %".769", %".770"
  %".772" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".773" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".774" = fadd double %".772", %".773"
  %".775" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_8" = fadd double %".774", %".775"
  %".777" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".778" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".779" = fadd double %".777", %".778"
  %".780" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_8" = fadd double %".779", %".780"
  %".782" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".783" = fmul double %"V_RAnkSag_y", %"W_FB_R3_01"
  %".784" = fadd double %".782", %".783"
  %".785" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_9" = fadd double %".784", %".785"
  %".787" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_10"
  %".788" = fmul double %"V_RAnkSag_y", %"W_FB_R3_11"
  %".789" = fadd double %".787", %".788"
  %".790" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_12"
  %"V_1_9" = fadd double %".789", %".790"
  %".792" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".793" = fmul double %"V_RAnkSag_y", %"W_FB_R3_21"
  %".794" = fadd double %".792", %".793"
  %".795" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_9" = fadd double %".794", %".795"
  %".797" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".798" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".799" = fadd double %".797", %".798"
  %".800" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_9" = fadd double %".799", %".800"
  %".802" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".803" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".804" = fadd double %".802", %".803"
  %".805" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_9" = fadd double %".804", %".805"
  %".807" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".808" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".809" = fadd double %".807", %".808"
  %".810" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_9" = fadd double %".809", %".810"
  %".812" = getelementptr inbounds double, double* %"q", i64 9
  %".813" = load double, double* %".812"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".813")
  %".815" = fmul double %"C_LHipSag", %"W_FB_R3_00"
  %".816" = getelementptr inbounds double, double* %"q", i64 9
  %".817" = load double, double* %".816"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".817")
  %".819" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".815", %".819"
  %".821" = fmul double %"C_LHipSag", %"S_FB_R2"
  %".822" = fmul double %"S_LHipSag", %"W_FB_R3_00"
  %"W_LHipSag_02" = fadd double %".821", %".822"
  %".824" = getelementptr inbounds double, double* %"q", i64 10
  %".825" = load double, double* %".824"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".825")
  %".827" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".828" = getelementptr inbounds double, double* %"q", i64 10
  %".829" = load double, double* %".828"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".829")
  %".831" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".827", %".831"
  %".833" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".834" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".833", %".834"
  %".836" = getelementptr inbounds double, double* %"q", i64 11
  %".837" = load double, double* %".836"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".837")
  %".839" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".840" = getelementptr inbounds double, double* %"q", i64 11
  %".841" = load double, double* %".840"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".841")
  %".843" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".839", %".843"
  %".845" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".846" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".845", %".846"
  %".848" = getelementptr inbounds double, double* %"params", i64 92
  %"d_LHipMot_y" = load double, double* %".848"
  %".850" = fmul double %"W_FB_R3_01", %"d_LHipMot_y"
  %"P_LHipSag_x" = fadd double %"q_FB_T1", %".850"
  %".852" = getelementptr inbounds double, double* %"params", i64 105
  %"d_LThighUpLeg_y" = load double, double* %".852"
  %".854" = fmul double %"W_FB_R3_01", %"d_LThighUpLeg_y"
  %".855" = fadd double %"P_LHipSag_x", %".854"
  %".856" = getelementptr inbounds double, double* %"params", i64 132
  %"d_LLowLeg_z" = load double, double* %".856"
  %".858" = getelementptr inbounds double, double* %"params", i64 119
  %"d_LThighLowLeg_z" = load double, double* %".858"
  %".860" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".861" = fmul double %"W_LHipSag_02", %".860"
  %"P_LKneeSag_x" = fadd double %".855", %".861"
  %".863" = getelementptr inbounds double, double* %"params", i64 145
  %"d_LFootmot_z" = load double, double* %".863"
  %".865" = fmul double %"W_LKneeSag_02", %"d_LFootmot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".865"
  %".867" = getelementptr inbounds double, double* %"params", i64 378
  %"dpt_l_heel_x" = load double, double* %".867"
  %".869" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %".870" = fadd double %"P_LAnkSag_x", %".869"
  %".871" = getelementptr inbounds double, double* %"params", i64 380
  %"dpt_l_heel_z" = load double, double* %".871"
  %".873" = fmul double %"W_LAnkSag_02", %"dpt_l_heel_z"
  %"PT_l_heel_x" = fadd double %".870", %".873"
  %".875" = fmul double %"C_LHipSag", %"W_FB_R3_10"
  %".876" = fmul double %"S_LHipSag", %"W_FB_R2_12"
  %"W_LHipSag_10" = fsub double %".875", %".876"
  %".878" = fmul double %"C_LHipSag", %"W_FB_R2_12"
  %".879" = fmul double %"S_LHipSag", %"W_FB_R3_10"
  %"W_LHipSag_12" = fadd double %".878", %".879"
  %".881" = fmul double %"C_LKneeSag", %"W_LHipSag_10"
  %".882" = fmul double %"S_LKneeSag", %"W_LHipSag_12"
  %"W_LKneeSag_10" = fsub double %".881", %".882"
  %".884" = fmul double %"C_LKneeSag", %"W_LHipSag_12"
  %".885" = fmul double %"S_LKneeSag", %"W_LHipSag_10"
  %"W_LKneeSag_12" = fadd double %".884", %".885"
  %".887" = fmul double %"C_LAnkSag", %"W_LKneeSag_10"
  %".888" = fmul double %"S_LAnkSag", %"W_LKneeSag_12"
  %"W_LAnkSag_10" = fsub double %".887", %".888"
  %".890" = fmul double %"C_LAnkSag", %"W_LKneeSag_12"
  %".891" = fmul double %"S_LAnkSag", %"W_LKneeSag_10"
  %"W_LAnkSag_12" = fadd double %".890", %".891"
  %".893" = fmul double %"W_FB_R3_11", %"d_LHipMot_y"
  %"P_LHipSag_y" = fadd double %"q_FB_T2", %".893"
  %".895" = fmul double %"W_FB_R3_11", %"d_LThighUpLeg_y"
  %".896" = fadd double %"P_LHipSag_y", %".895"
  %".897" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".898" = fmul double %"W_LHipSag_12", %".897"
  %"P_LKneeSag_y" = fadd double %".896", %".898"
  %".900" = fmul double %"W_LKneeSag_12", %"d_LFootmot_z"
  %"P_LAnkSag_y" = fadd double %"P_LKneeSag_y", %".900"
  %".902" = fmul double %"W_LAnkSag_10", %"dpt_l_heel_x"
  %".903" = fadd double %"P_LAnkSag_y", %".902"
  %".904" = fmul double %"W_LAnkSag_12", %"dpt_l_heel_z"
  %"PT_l_heel_y" = fadd double %".903", %".904"
  %".906" = fmul double %"C_LHipSag", %"W_FB_R3_20"
  %".907" = fmul double %"S_LHipSag", %"W_FB_R2_22"
  %"W_LHipSag_20" = fsub double %".906", %".907"
  %".909" = fmul double %"C_LHipSag", %"W_FB_R2_22"
  %".910" = fmul double %"S_LHipSag", %"W_FB_R3_20"
  %"W_LHipSag_22" = fadd double %".909", %".910"
  %".912" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".913" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".912", %".913"
  %".915" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".916" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".915", %".916"
  %".918" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".919" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".918", %".919"
  %".921" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".922" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".921", %".922"
  %".924" = fmul double %"W_FB_R3_21", %"d_LHipMot_y"
  %"P_LHipSag_z" = fadd double %"q_FB_T3", %".924"
  %".926" = fmul double %"W_FB_R3_21", %"d_LThighUpLeg_y"
  %".927" = fadd double %"P_LHipSag_z", %".926"
  %".928" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".929" = fmul double %"W_LHipSag_22", %".928"
  %"P_LKneeSag_z" = fadd double %".927", %".929"
  %".931" = fmul double %"W_LKneeSag_22", %"d_LFootmot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".931"
  %".933" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %".934" = fadd double %"P_LAnkSag_z", %".933"
  %".935" = fmul double %"W_LAnkSag_22", %"dpt_l_heel_z"
  %"PT_l_heel_z" = fadd double %".934", %".935"
  %".937" = getelementptr inbounds double, double* %"qd", i64 9
  %"qd_LHipSag" = load double, double* %".937"
  %"OM_LHipSag_y" = fadd double %"OMp_FB_R3_y", %"qd_LHipSag"
  %".940" = getelementptr inbounds double, double* %"qd", i64 10
  %"qd_LKneeSag" = load double, double* %".940"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".943" = fmul double %"C_LHipSag", %"OMp_FB_R3_x"
  %".944" = fmul double %"OM_FB_R3_z", %"S_LHipSag"
  %"OMp_LHipSag_x" = fsub double %".943", %".944"
  %".946" = fmul double %"C_LHipSag", %"OM_FB_R3_z"
  %".947" = fmul double %"OMp_FB_R3_x", %"S_LHipSag"
  %"OMp_LHipSag_z" = fadd double %".946", %".947"
  %".949" = fmul double %"OM_FB_R3_z", %"d_LHipMot_y"
  %".950" = fsub double %"V_FB_R3_x", %".949"
  %".951" = fmul double %"C_LHipSag", %".950"
  %".952" = fmul double %"OMp_FB_R3_x", %"d_LHipMot_y"
  %".953" = fadd double %"V_FB_R2_z", %".952"
  %".954" = fmul double %"S_LHipSag", %".953"
  %"V_LHipSag_x" = fsub double %".951", %".954"
  %".956" = fmul double %"OMp_FB_R3_x", %"d_LHipMot_y"
  %".957" = fadd double %"V_FB_R2_z", %".956"
  %".958" = fmul double %"C_LHipSag", %".957"
  %".959" = fmul double %"OM_FB_R3_z", %"d_LHipMot_y"
  %".960" = fsub double %"V_FB_R3_x", %".959"
  %".961" = fmul double %"S_LHipSag", %".960"
  %"V_LHipSag_z" = fadd double %".958", %".961"
  %".963" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".964" = fmul double %"OM_LHipSag_y", %".963"
  %".965" = fadd double %"V_LHipSag_x", %".964"
  %".966" = fmul double %"OMp_LHipSag_z", %"d_LThighUpLeg_y"
  %".967" = fsub double %".965", %".966"
  %".968" = fmul double %"C_LKneeSag", %".967"
  %".969" = fmul double %"OMp_LHipSag_x", %"d_LThighUpLeg_y"
  %".970" = fadd double %"V_LHipSag_z", %".969"
  %".971" = fmul double %"S_LKneeSag", %".970"
  %"V_LKneeSag_x" = fsub double %".968", %".971"
  %".973" = fmul double %"OMp_LHipSag_x", %"d_LThighUpLeg_y"
  %".974" = fadd double %"V_LHipSag_z", %".973"
  %".975" = fmul double %"C_LKneeSag", %".974"
  %".976" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".977" = fmul double %"OM_LHipSag_y", %".976"
  %".978" = fadd double %"V_LHipSag_x", %".977"
  %".979" = fmul double %"OMp_LHipSag_z", %"d_LThighUpLeg_y"
  %".980" = fsub double %".978", %".979"
  %".981" = fmul double %"S_LKneeSag", %".980"
  %"V_LKneeSag_z" = fadd double %".975", %".981"
  %".983" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".984" = fadd double %"V_LKneeSag_x", %".983"
  %".985" = fmul double %"C_LAnkSag", %".984"
  %".986" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".985", %".986"
  %".988" = fmul double %"C_LKneeSag", %"OMp_LHipSag_x"
  %".989" = fmul double %"OMp_LHipSag_z", %"S_LKneeSag"
  %"OMp_LKneeSag_x" = fsub double %".988", %".989"
  %".991" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".992" = fmul double %"OMp_LHipSag_x", %".991"
  %"V_LKneeSag_y" = fsub double %"V_FB_R3_y", %".992"
  %".994" = fmul double %"OMp_LKneeSag_x", %"d_LFootmot_z"
  %"V_LAnkSag_y" = fsub double %"V_LKneeSag_y", %".994"
  %".996" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".997" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".998" = fadd double %"V_LKneeSag_x", %".997"
  %".999" = fmul double %"S_LAnkSag", %".998"
  %"V_LAnkSag_z" = fadd double %".996", %".999"
  %".1001" = getelementptr inbounds double, double* %"qd", i64 11
  %"qd_LAnkSag" = load double, double* %".1001"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WD_l_heel_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_heel_z"
  %".1005" = fmul double %"C_LKneeSag", %"OMp_LHipSag_z"
  %".1006" = fmul double %"OMp_LHipSag_x", %"S_LKneeSag"
  %"OMp_LKneeSag_z" = fadd double %".1005", %".1006"
  %".1008" = fmul double %"C_LAnkSag", %"OMp_LKneeSag_x"
  %".1009" = fmul double %"OMp_LKneeSag_z", %"S_LAnkSag"
  %"OMp_LAnkSag_x" = fsub double %".1008", %".1009"
  %".1011" = fmul double %"C_LAnkSag", %"OMp_LKneeSag_z"
  %".1012" = fmul double %"OMp_LKneeSag_x", %"S_LAnkSag"
  %"OMp_LAnkSag_z" = fadd double %".1011", %".1012"
  %".1014" = fmul double %"OMp_LAnkSag_z", %"dpt_l_heel_x"
  %".1015" = fmul double %"OMp_LAnkSag_x", %"dpt_l_heel_z"
  %"WD_l_heel_y" = fsub double %".1014", %".1015"
  %".1017" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".1017", %"dpt_l_heel_x"
  %".1019" = fadd double %"V_LAnkSag_y", %"WD_l_heel_y"
  %".1020" = fmul double %"W_FB_R3_01", %".1019"
  %".1021" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".1022" = fmul double %"W_LAnkSag_00", %".1021"
  %".1023" = fadd double %".1020", %".1022"
  %".1024" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".1025" = fmul double %"W_LAnkSag_02", %".1024"
  %"V_0_10" = fadd double %".1023", %".1025"
  %".1027" = fadd double %"V_LAnkSag_y", %"WD_l_heel_y"
  %".1028" = fmul double %"W_FB_R3_11", %".1027"
  %".1029" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".1030" = fmul double %"W_LAnkSag_10", %".1029"
  %".1031" = fadd double %".1028", %".1030"
  %".1032" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".1033" = fmul double %"W_LAnkSag_12", %".1032"
  %"V_1_10" = fadd double %".1031", %".1033"
  %".1035" = fadd double %"V_LAnkSag_y", %"WD_l_heel_y"
  %".1036" = fmul double %"W_FB_R3_21", %".1035"
  %".1037" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".1038" = fmul double %"W_LAnkSag_20", %".1037"
  %".1039" = fadd double %".1036", %".1038"
  %".1040" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".1041" = fmul double %"W_LAnkSag_22", %".1040"
  %"V_2_10" = fadd double %".1039", %".1041"
  %".1043" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1044" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1045" = fadd double %".1043", %".1044"
  %".1046" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_10" = fadd double %".1045", %".1046"
  %".1048" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1049" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1050" = fadd double %".1048", %".1049"
  %".1051" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_10" = fadd double %".1050", %".1051"
  %".1053" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1054" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1055" = fadd double %".1053", %".1054"
  %".1056" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_10" = fadd double %".1055", %".1056"
  %".1058" = getelementptr inbounds double, double* %"params", i64 381
  %"dpt_l_ball_x" = load double, double* %".1058"
  %".1060" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %".1061" = fadd double %"P_LAnkSag_x", %".1060"
  %".1062" = getelementptr inbounds double, double* %"params", i64 383
  %"dpt_l_ball_z" = load double, double* %".1062"
  %".1064" = fmul double %"W_LAnkSag_02", %"dpt_l_ball_z"
  %"PT_l_ball_x" = fadd double %".1061", %".1064"
  %".1066" = fmul double %"W_LAnkSag_10", %"dpt_l_ball_x"
  %".1067" = fadd double %"P_LAnkSag_y", %".1066"
  %".1068" = fmul double %"W_LAnkSag_12", %"dpt_l_ball_z"
  %"PT_l_ball_y" = fadd double %".1067", %".1068"
  %".1070" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %".1071" = fadd double %"P_LAnkSag_z", %".1070"
  %".1072" = fmul double %"W_LAnkSag_22", %"dpt_l_ball_z"
  %"PT_l_ball_z" = fadd double %".1071", %".1072"
  %"WD_l_ball_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_ball_z"
  %".1075" = fmul double %"OMp_LAnkSag_z", %"dpt_l_ball_x"
  %".1076" = fmul double %"OMp_LAnkSag_x", %"dpt_l_ball_z"
  %"WD_l_ball_y" = fsub double %".1075", %".1076"
  %".1078" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".1078", %"dpt_l_ball_x"
  %".1080" = fadd double %"V_LAnkSag_y", %"WD_l_ball_y"
  %".1081" = fmul double %"W_FB_R3_01", %".1080"
  %".1082" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".1083" = fmul double %"W_LAnkSag_00", %".1082"
  %".1084" = fadd double %".1081", %".1083"
  %".1085" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".1086" = fmul double %"W_LAnkSag_02", %".1085"
  %"V_0_11" = fadd double %".1084", %".1086"
  %".1088" = fadd double %"V_LAnkSag_y", %"WD_l_ball_y"
  %".1089" = fmul double %"W_FB_R3_11", %".1088"
  %".1090" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".1091" = fmul double %"W_LAnkSag_10", %".1090"
  %".1092" = fadd double %".1089", %".1091"
  %".1093" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".1094" = fmul double %"W_LAnkSag_12", %".1093"
  %"V_1_11" = fadd double %".1092", %".1094"
  %".1096" = fadd double %"V_LAnkSag_y", %"WD_l_ball_y"
  %".1097" = fmul double %"W_FB_R3_21", %".1096"
  %".1098" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".1099" = fmul double %"W_LAnkSag_20", %".1098"
  %".1100" = fadd double %".1097", %".1099"
  %".1101" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".1102" = fmul double %"W_LAnkSag_22", %".1101"
  %"V_2_11" = fadd double %".1100", %".1102"
  %".1104" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1105" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1106" = fadd double %".1104", %".1105"
  %".1107" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_11" = fadd double %".1106", %".1107"
  %".1109" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1110" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1111" = fadd double %".1109", %".1110"
  %".1112" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_11" = fadd double %".1111", %".1112"
  %".1114" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1115" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1116" = fadd double %".1114", %".1115"
  %".1117" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_11" = fadd double %".1116", %".1117"
  %".1119" = getelementptr inbounds double, double* %"params", i64 385
  %"dpt_l_sole_front_left_y" = load double, double* %".1119"
  %".1121" = fmul double %"W_FB_R3_01", %"dpt_l_sole_front_left_y"
  %".1122" = fadd double %"P_LAnkSag_x", %".1121"
  %".1123" = getelementptr inbounds double, double* %"params", i64 384
  %"dpt_l_sole_front_left_x" = load double, double* %".1123"
  %".1125" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_left_x"
  %".1126" = fadd double %".1122", %".1125"
  %".1127" = getelementptr inbounds double, double* %"params", i64 386
  %"dpt_l_sole_front_left_z" = load double, double* %".1127"
  %".1129" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_x" = fadd double %".1126", %".1129"
  %".1131" = fmul double %"W_FB_R3_11", %"dpt_l_sole_front_left_y"
  %".1132" = fadd double %"P_LAnkSag_y", %".1131"
  %".1133" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_front_left_x"
  %".1134" = fadd double %".1132", %".1133"
  %".1135" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_y" = fadd double %".1134", %".1135"
  %".1137" = fmul double %"W_FB_R3_21", %"dpt_l_sole_front_left_y"
  %".1138" = fadd double %"P_LAnkSag_z", %".1137"
  %".1139" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_left_x"
  %".1140" = fadd double %".1138", %".1139"
  %".1141" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_z" = fadd double %".1140", %".1141"
  %".1143" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_z"
  %".1144" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_left_y"
  %"WD_l_sole_front_left_x" = fsub double %".1143", %".1144"
  %".1146" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_left_x"
  %".1147" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_left_z"
  %"WD_l_sole_front_left_y" = fsub double %".1146", %".1147"
  %".1149" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_left_y"
  %".1150" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_x"
  %"WD_l_sole_front_left_z" = fsub double %".1149", %".1150"
  %".1152" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_left_y"
  %".1153" = fmul double %"W_FB_R3_01", %".1152"
  %".1154" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".1155" = fmul double %"W_LAnkSag_00", %".1154"
  %".1156" = fadd double %".1153", %".1155"
  %".1157" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".1158" = fmul double %"W_LAnkSag_02", %".1157"
  %"V_0_12" = fadd double %".1156", %".1158"
  %".1160" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_left_y"
  %".1161" = fmul double %"W_FB_R3_11", %".1160"
  %".1162" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".1163" = fmul double %"W_LAnkSag_10", %".1162"
  %".1164" = fadd double %".1161", %".1163"
  %".1165" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".1166" = fmul double %"W_LAnkSag_12", %".1165"
  %"V_1_12" = fadd double %".1164", %".1166"
  %".1168" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_left_y"
  %".1169" = fmul double %"W_FB_R3_21", %".1168"
  %".1170" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".1171" = fmul double %"W_LAnkSag_20", %".1170"
  %".1172" = fadd double %".1169", %".1171"
  %".1173" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".1174" = fmul double %"W_LAnkSag_22", %".1173"
  %"V_2_12" = fadd double %".1172", %".1174"
  %".1176" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1177" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1178" = fadd double %".1176", %".1177"
  %".1179" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_12" = fadd double %".1178", %".1179"
  %".1181" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1182" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1183" = fadd double %".1181", %".1182"
  %".1184" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_12" = fadd double %".1183", %".1184"
  %".1186" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1187" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1188" = fadd double %".1186", %".1187"
  %".1189" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_12" = fadd double %".1188", %".1189"
  %".1191" = getelementptr inbounds double, double* %"params", i64 388
  %"dpt_l_sole_front_right_y" = load double, double* %".1191"
  %".1193" = fmul double %"W_FB_R3_01", %"dpt_l_sole_front_right_y"
  %".1194" = fadd double %"P_LAnkSag_x", %".1193"
  %".1195" = getelementptr inbounds double, double* %"params", i64 387
  %"dpt_l_sole_front_right_x" = load double, double* %".1195"
  %".1197" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_right_x"
  %".1198" = fadd double %".1194", %".1197"
  %".1199" = getelementptr inbounds double, double* %"params", i64 389
  %"dpt_l_sole_front_right_z" = load double, double* %".1199"
  %".1201" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_x" = fadd double %".1198", %".1201"
  %".1203" = fmul double %"W_FB_R3_11", %"dpt_l_sole_front_right_y"
  %".1204" = fadd double %"P_LAnkSag_y", %".1203"
  %".1205" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_front_right_x"
  %".1206" = fadd double %".1204", %".1205"
  %".1207" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_y" = fadd double %".1206", %".1207"
  %".1209" = fmul double %"W_FB_R3_21", %"dpt_l_sole_front_right_y"
  %".1210" = fadd double %"P_LAnkSag_z", %".1209"
  %".1211" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_right_x"
  %".1212" = fadd double %".1210", %".1211"
  %".1213" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_z" = fadd double %".1212", %".1213"
  %".1215" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_z"
  %".1216" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_right_y"
  %"WD_l_sole_front_right_x" = fsub double %".1215", %".1216"
  %".1218" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_right_x"
  %".1219" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_right_z"
  %"WD_l_sole_front_right_y" = fsub double %".1218", %".1219"
  %".1221" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_right_y"
  %".1222" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_x"
  %"WD_l_sole_front_right_z" = fsub double %".1221", %".1222"
  %".1224" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_right_y"
  %".1225" = fmul double %"W_FB_R3_01", %".1224"
  %".1226" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".1227" = fmul double %"W_LAnkSag_00", %".1226"
  %".1228" = fadd double %".1225", %".1227"
  %".1229" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".1230" = fmul double %"W_LAnkSag_02", %".1229"
  %"V_0_13" = fadd double %".1228", %".1230"
  %".1232" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_right_y"
  %".1233" = fmul double %"W_FB_R3_11", %".1232"
  %".1234" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".1235" = fmul double %"W_LAnkSag_10", %".1234"
  %".1236" = fadd double %".1233", %".1235"
  %".1237" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".1238" = fmul double %"W_LAnkSag_12", %".1237"
  %"V_1_13" = fadd double %".1236", %".1238"
  %".1240" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_right_y"
  %".1241" = fmul double %"W_FB_R3_21", %".1240"
  %".1242" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".1243" = fmul double %"W_LAnkSag_20", %".1242"
  %".1244" = fadd double %".1241", %".1243"
  %".1245" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".1246" = fmul double %"W_LAnkSag_22", %".1245"
  %"V_2_13" = fadd double %".1244", %".1246"
  %".1248" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1249" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1250" = fadd double %".1248", %".1249"
  %".1251" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_13" = fadd double %".1250", %".1251"
  %".1253" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1254" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1255" = fadd double %".1253", %".1254"
  %".1256" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_13" = fadd double %".1255", %".1256"
  %".1258" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1259" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1260" = fadd double %".1258", %".1259"
  %".1261" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_13" = fadd double %".1260", %".1261"
  %".1263" = getelementptr inbounds double, double* %"params", i64 391
  %"dpt_l_sole_back_left_y" = load double, double* %".1263"
  %".1265" = fmul double %"W_FB_R3_01", %"dpt_l_sole_back_left_y"
  %".1266" = fadd double %"P_LAnkSag_x", %".1265"
  %".1267" = getelementptr inbounds double, double* %"params", i64 390
  %"dpt_l_sole_back_left_x" = load double, double* %".1267"
  %".1269" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_left_x"
  %".1270" = fadd double %".1266", %".1269"
  %".1271" = getelementptr inbounds double, double* %"params", i64 392
  %"dpt_l_sole_back_left_z" = load double, double* %".1271"
  %".1273" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_x" = fadd double %".1270", %".1273"
  %".1275" = fmul double %"W_FB_R3_11", %"dpt_l_sole_back_left_y"
  %".1276" = fadd double %"P_LAnkSag_y", %".1275"
  %".1277" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_back_left_x"
  %".1278" = fadd double %".1276", %".1277"
  %".1279" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_y" = fadd double %".1278", %".1279"
  %".1281" = fmul double %"W_FB_R3_21", %"dpt_l_sole_back_left_y"
  %".1282" = fadd double %"P_LAnkSag_z", %".1281"
  %".1283" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_left_x"
  %".1284" = fadd double %".1282", %".1283"
  %".1285" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_z" = fadd double %".1284", %".1285"
  %".1287" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_z"
  %".1288" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_left_y"
  %"WD_l_sole_back_left_x" = fsub double %".1287", %".1288"
  %".1290" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_left_x"
  %".1291" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_left_z"
  %"WD_l_sole_back_left_y" = fsub double %".1290", %".1291"
  %".1293" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_left_y"
  %".1294" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_x"
  %"WD_l_sole_back_left_z" = fsub double %".1293", %".1294"
  %".1296" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_left_y"
  %".1297" = fmul double %"W_FB_R3_01", %".1296"
  %".1298" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".1299" = fmul double %"W_LAnkSag_00", %".1298"
  %".1300" = fadd double %".1297", %".1299"
  %".1301" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".1302" = fmul double %"W_LAnkSag_02", %".1301"
  %"V_0_14" = fadd double %".1300", %".1302"
  %".1304" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_left_y"
  %".1305" = fmul double %"W_FB_R3_11", %".1304"
  %".1306" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".1307" = fmul double %"W_LAnkSag_10", %".1306"
  %".1308" = fadd double %".1305", %".1307"
  %".1309" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".1310" = fmul double %"W_LAnkSag_12", %".1309"
  %"V_1_14" = fadd double %".1308", %".1310"
  %".1312" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_left_y"
  %".1313" = fmul double %"W_FB_R3_21", %".1312"
  %".1314" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".1315" = fmul double %"W_LAnkSag_20", %".1314"
  %".1316" = fadd double %".1313", %".1315"
  %".1317" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".1318" = fmul double %"W_LAnkSag_22", %".1317"
  %"V_2_14" = fadd double %".1316", %".1318"
  %".1320" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1321" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1322" = fadd double %".1320", %".1321"
  %".1323" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_14" = fadd double %".1322", %".1323"
  %".1325" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1326" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1327" = fadd double %".1325", %".1326"
  %".1328" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_14" = fadd double %".1327", %".1328"
  %".1330" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1331" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1332" = fadd double %".1330", %".1331"
  %".1333" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_14" = fadd double %".1332", %".1333"
  %".1335" = getelementptr inbounds double, double* %"params", i64 394
  %"dpt_l_sole_back_right_y" = load double, double* %".1335"
  %".1337" = fmul double %"W_FB_R3_01", %"dpt_l_sole_back_right_y"
  %".1338" = fadd double %"P_LAnkSag_x", %".1337"
  %".1339" = getelementptr inbounds double, double* %"params", i64 393
  %"dpt_l_sole_back_right_x" = load double, double* %".1339"
  %".1341" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_right_x"
  %".1342" = fadd double %".1338", %".1341"
  %".1343" = getelementptr inbounds double, double* %"params", i64 395
  %"dpt_l_sole_back_right_z" = load double, double* %".1343"
  %".1345" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_x" = fadd double %".1342", %".1345"
  %".1347" = fmul double %"W_FB_R3_11", %"dpt_l_sole_back_right_y"
  %".1348" = fadd double %"P_LAnkSag_y", %".1347"
  %".1349" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_back_right_x"
  %".1350" = fadd double %".1348", %".1349"
  %".1351" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_y" = fadd double %".1350", %".1351"
  %".1353" = fmul double %"W_FB_R3_21", %"dpt_l_sole_back_right_y"
  %".1354" = fadd double %"P_LAnkSag_z", %".1353"
  %".1355" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_right_x"
  %".1356" = fadd double %".1354", %".1355"
  %".1357" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_z" = fadd double %".1356", %".1357"
  %".1359" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_z"
  %".1360" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_right_y"
  %"WD_l_sole_back_right_x" = fsub double %".1359", %".1360"
  %".1362" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_right_x"
  %".1363" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_right_z"
  %"WD_l_sole_back_right_y" = fsub double %".1362", %".1363"
  %".1365" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_right_y"
  %".1366" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_x"
  %"WD_l_sole_back_right_z" = fsub double %".1365", %".1366"
  %".1368" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_right_y"
  %".1369" = fmul double %"W_FB_R3_01", %".1368"
  %".1370" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".1371" = fmul double %"W_LAnkSag_00", %".1370"
  %".1372" = fadd double %".1369", %".1371"
  %".1373" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".1374" = fmul double %"W_LAnkSag_02", %".1373"
  %"V_0_15" = fadd double %".1372", %".1374"
  %".1376" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_right_y"
  %".1377" = fmul double %"W_FB_R3_11", %".1376"
  %".1378" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".1379" = fmul double %"W_LAnkSag_10", %".1378"
  %".1380" = fadd double %".1377", %".1379"
  %".1381" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".1382" = fmul double %"W_LAnkSag_12", %".1381"
  %"V_1_15" = fadd double %".1380", %".1382"
  %".1384" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_right_y"
  %".1385" = fmul double %"W_FB_R3_21", %".1384"
  %".1386" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".1387" = fmul double %"W_LAnkSag_20", %".1386"
  %".1388" = fadd double %".1385", %".1387"
  %".1389" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".1390" = fmul double %"W_LAnkSag_22", %".1389"
  %"V_2_15" = fadd double %".1388", %".1390"
  %".1392" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1393" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1394" = fadd double %".1392", %".1393"
  %".1395" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_15" = fadd double %".1394", %".1395"
  %".1397" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1398" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1399" = fadd double %".1397", %".1398"
  %".1400" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_15" = fadd double %".1399", %".1400"
  %".1402" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1403" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1404" = fadd double %".1402", %".1403"
  %".1405" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_15" = fadd double %".1404", %".1405"
  %".1407" = getelementptr inbounds double, double* %"params", i64 398
  %"dpt_l_sole_z" = load double, double* %".1407"
  %".1409" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_z"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".1409"
  %".1411" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_z"
  %"PT_l_sole_y" = fadd double %"P_LAnkSag_y", %".1411"
  %".1413" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_z"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".1413"
  %"WD_l_sole_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_z"
  %".1416" = fsub double 0x8000000000000000, %"OMp_LAnkSag_x"
  %"WD_l_sole_y" = fmul double %".1416", %"dpt_l_sole_z"
  %".1418" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".1419" = fadd double %"V_LAnkSag_y", %"WD_l_sole_y"
  %".1420" = fmul double %"W_FB_R3_01", %".1419"
  %".1421" = fadd double %".1418", %".1420"
  %".1422" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".1423" = fmul double %"W_LAnkSag_00", %".1422"
  %"V_0_16" = fadd double %".1421", %".1423"
  %".1425" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_12"
  %".1426" = fadd double %"V_LAnkSag_y", %"WD_l_sole_y"
  %".1427" = fmul double %"W_FB_R3_11", %".1426"
  %".1428" = fadd double %".1425", %".1427"
  %".1429" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".1430" = fmul double %"W_LAnkSag_10", %".1429"
  %"V_1_16" = fadd double %".1428", %".1430"
  %".1432" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".1433" = fadd double %"V_LAnkSag_y", %"WD_l_sole_y"
  %".1434" = fmul double %"W_FB_R3_21", %".1433"
  %".1435" = fadd double %".1432", %".1434"
  %".1436" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".1437" = fmul double %"W_LAnkSag_20", %".1436"
  %"V_2_16" = fadd double %".1435", %".1437"
  %".1439" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1440" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1441" = fadd double %".1439", %".1440"
  %".1442" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_16" = fadd double %".1441", %".1442"
  %".1444" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1445" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1446" = fadd double %".1444", %".1445"
  %".1447" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_16" = fadd double %".1446", %".1447"
  %".1449" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1450" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1451" = fadd double %".1449", %".1450"
  %".1452" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_16" = fadd double %".1451", %".1452"
  %".1454" = getelementptr inbounds double, double* %"params", i64 401
  %"dpt_l_leg_ft_z" = load double, double* %".1454"
  %".1456" = fmul double %"W_LAnkSag_02", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_x" = fadd double %"P_LAnkSag_x", %".1456"
  %".1458" = fmul double %"W_LAnkSag_12", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_y" = fadd double %"P_LAnkSag_y", %".1458"
  %".1460" = fmul double %"W_LAnkSag_22", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_z" = fadd double %"P_LAnkSag_z", %".1460"
  %"WD_l_leg_ft_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_leg_ft_z"
  %".1463" = fsub double 0x8000000000000000, %"OMp_LAnkSag_x"
  %"WD_l_leg_ft_y" = fmul double %".1463", %"dpt_l_leg_ft_z"
  %".1465" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".1466" = fadd double %"V_LAnkSag_y", %"WD_l_leg_ft_y"
  %".1467" = fmul double %"W_FB_R3_01", %".1466"
  %".1468" = fadd double %".1465", %".1467"
  %".1469" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1470" = fmul double %"W_LAnkSag_00", %".1469"
  %"V_0_17" = fadd double %".1468", %".1470"
  %".1472" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_12"
  %".1473" = fadd double %"V_LAnkSag_y", %"WD_l_leg_ft_y"
  %".1474" = fmul double %"W_FB_R3_11", %".1473"
  %".1475" = fadd double %".1472", %".1474"
  %".1476" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1477" = fmul double %"W_LAnkSag_10", %".1476"
  %"V_1_17" = fadd double %".1475", %".1477"
  %".1479" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".1480" = fadd double %"V_LAnkSag_y", %"WD_l_leg_ft_y"
  %".1481" = fmul double %"W_FB_R3_21", %".1480"
  %".1482" = fadd double %".1479", %".1481"
  %".1483" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1484" = fmul double %"W_LAnkSag_20", %".1483"
  %"V_2_17" = fadd double %".1482", %".1484"
  %".1486" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1487" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1488" = fadd double %".1486", %".1487"
  %".1489" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_17" = fadd double %".1488", %".1489"
  %".1491" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1492" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1493" = fadd double %".1491", %".1492"
  %".1494" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_17" = fadd double %".1493", %".1494"
  %".1496" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1497" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1498" = fadd double %".1496", %".1497"
  %".1499" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_17" = fadd double %".1498", %".1499"
  %".1501" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".1502" = fmul double %"V_LAnkSag_y", %"W_FB_R3_01"
  %".1503" = fadd double %".1501", %".1502"
  %".1504" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_18" = fadd double %".1503", %".1504"
  %".1506" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_10"
  %".1507" = fmul double %"V_LAnkSag_y", %"W_FB_R3_11"
  %".1508" = fadd double %".1506", %".1507"
  %".1509" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_12"
  %"V_1_18" = fadd double %".1508", %".1509"
  %".1511" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".1512" = fmul double %"V_LAnkSag_y", %"W_FB_R3_21"
  %".1513" = fadd double %".1511", %".1512"
  %".1514" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_18" = fadd double %".1513", %".1514"
  %".1516" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1517" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1518" = fadd double %".1516", %".1517"
  %".1519" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_18" = fadd double %".1518", %".1519"
  %".1521" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1522" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1523" = fadd double %".1521", %".1522"
  %".1524" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_18" = fadd double %".1523", %".1524"
  %".1526" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1527" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1528" = fadd double %".1526", %".1527"
  %".1529" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_18" = fadd double %".1528", %".1529"
  %".1531" = fmul double %"W_FB_R3_01", %"d_RThighUpLeg_y"
  %"PT_r_hip_x" = fadd double %"P_RHipSag_x", %".1531"
  %".1533" = fmul double %"W_FB_R3_11", %"d_RThighUpLeg_y"
  %"PT_r_hip_y" = fadd double %"P_RHipSag_y", %".1533"
  %".1535" = fmul double %"W_FB_R3_21", %"d_RThighUpLeg_y"
  %"PT_r_hip_z" = fadd double %"P_RHipSag_z", %".1535"
  %".1537" = fsub double 0x8000000000000000, %"OMp_RHipSag_z"
  %"WD_r_hip_x" = fmul double %".1537", %"d_RThighUpLeg_y"
  %"WD_r_hip_z" = fmul double %"OMp_RHipSag_x", %"d_RThighUpLeg_y"
  %".1540" = fmul double %"V_FB_R3_y", %"W_FB_R3_01"
  %".1541" = fadd double %"V_RHipSag_x", %"WD_r_hip_x"
  %".1542" = fmul double %"W_RHipSag_00", %".1541"
  %".1543" = fadd double %".1540", %".1542"
  %".1544" = fadd double %"V_RHipSag_z", %"WD_r_hip_z"
  %".1545" = fmul double %"W_RHipSag_02", %".1544"
  %"V_0_19" = fadd double %".1543", %".1545"
  %".1547" = fmul double %"V_FB_R3_y", %"W_FB_R3_11"
  %".1548" = fadd double %"V_RHipSag_x", %"WD_r_hip_x"
  %".1549" = fmul double %"W_RHipSag_10", %".1548"
  %".1550" = fadd double %".1547", %".1549"
  %".1551" = fadd double %"V_RHipSag_z", %"WD_r_hip_z"
  %".1552" = fmul double %"W_RHipSag_12", %".1551"
  %"V_1_19" = fadd double %".1550", %".1552"
  %".1554" = fmul double %"V_FB_R3_y", %"W_FB_R3_21"
  %".1555" = fadd double %"V_RHipSag_x", %"WD_r_hip_x"
  %".1556" = fmul double %"W_RHipSag_20", %".1555"
  %".1557" = fadd double %".1554", %".1556"
  %".1558" = fadd double %"V_RHipSag_z", %"WD_r_hip_z"
  %".1559" = fmul double %"W_RHipSag_22", %".1558"
  %"V_2_19" = fadd double %".1557", %".1559"
  %".1561" = fmul double %"OM_RHipSag_y", %"W_FB_R3_01"
  %".1562" = fmul double %"OMp_RHipSag_x", %"W_RHipSag_00"
  %".1563" = fadd double %".1561", %".1562"
  %".1564" = fmul double %"OMp_RHipSag_z", %"W_RHipSag_02"
  %"OM_0_19" = fadd double %".1563", %".1564"
  %".1566" = fmul double %"OM_RHipSag_y", %"W_FB_R3_11"
  %".1567" = fmul double %"OMp_RHipSag_x", %"W_RHipSag_10"
  %".1568" = fadd double %".1566", %".1567"
  %".1569" = fmul double %"OMp_RHipSag_z", %"W_RHipSag_12"
  %"OM_1_19" = fadd double %".1568", %".1569"
  %".1571" = fmul double %"OM_RHipSag_y", %"W_FB_R3_21"
  %".1572" = fmul double %"OMp_RHipSag_x", %"W_RHipSag_20"
  %".1573" = fadd double %".1571", %".1572"
  %".1574" = fmul double %"OMp_RHipSag_z", %"W_RHipSag_22"
  %"OM_2_19" = fadd double %".1573", %".1574"
  %".1576" = fmul double %"W_FB_R3_01", %"d_LThighUpLeg_y"
  %"PT_l_hip_x" = fadd double %"P_LHipSag_x", %".1576"
  %".1578" = fmul double %"W_FB_R3_11", %"d_LThighUpLeg_y"
  %"PT_l_hip_y" = fadd double %"P_LHipSag_y", %".1578"
  %".1580" = fmul double %"W_FB_R3_21", %"d_LThighUpLeg_y"
  %"PT_l_hip_z" = fadd double %"P_LHipSag_z", %".1580"
  %".1582" = fsub double 0x8000000000000000, %"OMp_LHipSag_z"
  %"WD_l_hip_x" = fmul double %".1582", %"d_LThighUpLeg_y"
  %"WD_l_hip_z" = fmul double %"OMp_LHipSag_x", %"d_LThighUpLeg_y"
  %".1585" = fmul double %"V_FB_R3_y", %"W_FB_R3_01"
  %".1586" = fadd double %"V_LHipSag_x", %"WD_l_hip_x"
  %".1587" = fmul double %"W_LHipSag_00", %".1586"
  %".1588" = fadd double %".1585", %".1587"
  %".1589" = fadd double %"V_LHipSag_z", %"WD_l_hip_z"
  %".1590" = fmul double %"W_LHipSag_02", %".1589"
  %"V_0_20" = fadd double %".1588", %".1590"
  %".1592" = fmul double %"V_FB_R3_y", %"W_FB_R3_11"
  %".1593" = fadd double %"V_LHipSag_x", %"WD_l_hip_x"
  %".1594" = fmul double %"W_LHipSag_10", %".1593"
  %".1595" = fadd double %".1592", %".1594"
  %".1596" = fadd double %"V_LHipSag_z", %"WD_l_hip_z"
  %".1597" = fmul double %"W_LHipSag_12", %".1596"
  %"V_1_20" = fadd double %".1595", %".1597"
  %".1599" = fmul double %"V_FB_R3_y", %"W_FB_R3_21"
  %".1600" = fadd double %"V_LHipSag_x", %"WD_l_hip_x"
  %".1601" = fmul double %"W_LHipSag_20", %".1600"
  %".1602" = fadd double %".1599", %".1601"
  %".1603" = fadd double %"V_LHipSag_z", %"WD_l_hip_z"
  %".1604" = fmul double %"W_LHipSag_22", %".1603"
  %"V_2_20" = fadd double %".1602", %".1604"
  %".1606" = fmul double %"OM_LHipSag_y", %"W_FB_R3_01"
  %".1607" = fmul double %"OMp_LHipSag_x", %"W_LHipSag_00"
  %".1608" = fadd double %".1606", %".1607"
  %".1609" = fmul double %"OMp_LHipSag_z", %"W_LHipSag_02"
  %"OM_0_20" = fadd double %".1608", %".1609"
  %".1611" = fmul double %"OM_LHipSag_y", %"W_FB_R3_11"
  %".1612" = fmul double %"OMp_LHipSag_x", %"W_LHipSag_10"
  %".1613" = fadd double %".1611", %".1612"
  %".1614" = fmul double %"OMp_LHipSag_z", %"W_LHipSag_12"
  %"OM_1_20" = fadd double %".1613", %".1614"
  %".1616" = fmul double %"OM_LHipSag_y", %"W_FB_R3_21"
  %".1617" = fmul double %"OMp_LHipSag_x", %"W_LHipSag_20"
  %".1618" = fadd double %".1616", %".1617"
  %".1619" = fmul double %"OMp_LHipSag_z", %"W_LHipSag_22"
  %"OM_2_20" = fadd double %".1618", %".1619"
  %".1621" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %".1622" = fmul double %"V_FB_R3_x", %"W_FB_R3_00"
  %".1623" = fadd double %".1621", %".1622"
  %".1624" = fmul double %"V_FB_R3_y", %"W_FB_R3_01"
  %"V_0_21" = fadd double %".1623", %".1624"
  %".1626" = fmul double %"V_FB_R2_z", %"W_FB_R2_12"
  %".1627" = fmul double %"V_FB_R3_x", %"W_FB_R3_10"
  %".1628" = fadd double %".1626", %".1627"
  %".1629" = fmul double %"V_FB_R3_y", %"W_FB_R3_11"
  %"V_1_21" = fadd double %".1628", %".1629"
  %".1631" = fmul double %"V_FB_R2_z", %"W_FB_R2_22"
  %".1632" = fmul double %"V_FB_R3_x", %"W_FB_R3_20"
  %".1633" = fadd double %".1631", %".1632"
  %".1634" = fmul double %"V_FB_R3_y", %"W_FB_R3_21"
  %"V_2_21" = fadd double %".1633", %".1634"
  %".1636" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1637" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1638" = fadd double %".1636", %".1637"
  %".1639" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_21" = fadd double %".1638", %".1639"
  %".1641" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1642" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1643" = fadd double %".1641", %".1642"
  %".1644" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_21" = fadd double %".1643", %".1644"
  %".1646" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1647" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1648" = fadd double %".1646", %".1647"
  %".1649" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_21" = fadd double %".1648", %".1649"
  %".1651" = getelementptr inbounds double, double* %"params", i64 314
  %"d_imu_link_z" = load double, double* %".1651"
  %".1653" = fmul double %"S_FB_R2", %"d_imu_link_z"
  %".1654" = fadd double %"q_FB_T1", %".1653"
  %".1655" = getelementptr inbounds double, double* %"params", i64 312
  %"d_imu_link_x" = load double, double* %".1655"
  %".1657" = fmul double %"W_FB_R3_00", %"d_imu_link_x"
  %".1658" = fadd double %".1654", %".1657"
  %".1659" = getelementptr inbounds double, double* %"params", i64 313
  %"d_imu_link_y" = load double, double* %".1659"
  %".1661" = fmul double %"W_FB_R3_01", %"d_imu_link_y"
  %"PT_imu_x" = fadd double %".1658", %".1661"
  %".1663" = fmul double %"W_FB_R2_12", %"d_imu_link_z"
  %".1664" = fadd double %"q_FB_T2", %".1663"
  %".1665" = fmul double %"W_FB_R3_10", %"d_imu_link_x"
  %".1666" = fadd double %".1664", %".1665"
  %".1667" = fmul double %"W_FB_R3_11", %"d_imu_link_y"
  %"PT_imu_y" = fadd double %".1666", %".1667"
  %".1669" = fmul double %"W_FB_R2_22", %"d_imu_link_z"
  %".1670" = fadd double %"q_FB_T3", %".1669"
  %".1671" = fmul double %"W_FB_R3_20", %"d_imu_link_x"
  %".1672" = fadd double %".1670", %".1671"
  %".1673" = fmul double %"W_FB_R3_21", %"d_imu_link_y"
  %"PT_imu_z" = fadd double %".1672", %".1673"
  %".1675" = fmul double %"OMp_FB_R3_y", %"d_imu_link_z"
  %".1676" = fmul double %"OM_FB_R3_z", %"d_imu_link_y"
  %"WD_imu_x" = fsub double %".1675", %".1676"
  %".1678" = fmul double %"OM_FB_R3_z", %"d_imu_link_x"
  %".1679" = fmul double %"OMp_FB_R3_x", %"d_imu_link_z"
  %"WD_imu_y" = fsub double %".1678", %".1679"
  %".1681" = fmul double %"OMp_FB_R3_x", %"d_imu_link_y"
  %".1682" = fmul double %"OMp_FB_R3_y", %"d_imu_link_x"
  %"WD_imu_z" = fsub double %".1681", %".1682"
  %".1684" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1685" = fmul double %"S_FB_R2", %".1684"
  %".1686" = fadd double %"V_FB_R3_x", %"WD_imu_x"
  %".1687" = fmul double %"W_FB_R3_00", %".1686"
  %".1688" = fadd double %".1685", %".1687"
  %".1689" = fadd double %"V_FB_R3_y", %"WD_imu_y"
  %".1690" = fmul double %"W_FB_R3_01", %".1689"
  %"V_0_22" = fadd double %".1688", %".1690"
  %".1692" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1693" = fmul double %"W_FB_R2_12", %".1692"
  %".1694" = fadd double %"V_FB_R3_x", %"WD_imu_x"
  %".1695" = fmul double %"W_FB_R3_10", %".1694"
  %".1696" = fadd double %".1693", %".1695"
  %".1697" = fadd double %"V_FB_R3_y", %"WD_imu_y"
  %".1698" = fmul double %"W_FB_R3_11", %".1697"
  %"V_1_22" = fadd double %".1696", %".1698"
  %".1700" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1701" = fmul double %"W_FB_R2_22", %".1700"
  %".1702" = fadd double %"V_FB_R3_x", %"WD_imu_x"
  %".1703" = fmul double %"W_FB_R3_20", %".1702"
  %".1704" = fadd double %".1701", %".1703"
  %".1705" = fadd double %"V_FB_R3_y", %"WD_imu_y"
  %".1706" = fmul double %"W_FB_R3_21", %".1705"
  %"V_2_22" = fadd double %".1704", %".1706"
  %".1708" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1709" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1710" = fadd double %".1708", %".1709"
  %".1711" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_22" = fadd double %".1710", %".1711"
  %".1713" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1714" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1715" = fadd double %".1713", %".1714"
  %".1716" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_22" = fadd double %".1715", %".1716"
  %".1718" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1719" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1720" = fadd double %".1718", %".1719"
  %".1721" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_22" = fadd double %".1720", %".1721"
  %".1723" = getelementptr inbounds double, double* %"params", i64 169
  %"d_DWL_x" = load double, double* %".1723"
  %".1725" = getelementptr inbounds double, double* %"params", i64 417
  %"dpt_trunk_com_x" = load double, double* %".1725"
  %"d_trunk_com_x" = fadd double %"d_DWL_x", %"dpt_trunk_com_x"
  %".1728" = getelementptr inbounds double, double* %"params", i64 171
  %"d_DWL_z" = load double, double* %".1728"
  %".1730" = getelementptr inbounds double, double* %"params", i64 197
  %"d_DWYTorso_z" = load double, double* %".1730"
  %".1732" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1733" = getelementptr inbounds double, double* %"params", i64 419
  %"dpt_trunk_com_z" = load double, double* %".1733"
  %"d_trunk_com_z" = fadd double %".1732", %"dpt_trunk_com_z"
  %".1736" = fmul double %"S_FB_R2", %"d_trunk_com_z"
  %".1737" = fadd double %"q_FB_T1", %".1736"
  %".1738" = fmul double %"W_FB_R3_00", %"d_trunk_com_x"
  %".1739" = fadd double %".1737", %".1738"
  %".1740" = getelementptr inbounds double, double* %"params", i64 418
  %"dpt_trunk_com_y" = load double, double* %".1740"
  %".1742" = fmul double %"W_FB_R3_01", %"dpt_trunk_com_y"
  %"PT_trunk_com_x" = fadd double %".1739", %".1742"
  %".1744" = fmul double %"W_FB_R2_12", %"d_trunk_com_z"
  %".1745" = fadd double %"q_FB_T2", %".1744"
  %".1746" = fmul double %"W_FB_R3_10", %"d_trunk_com_x"
  %".1747" = fadd double %".1745", %".1746"
  %".1748" = fmul double %"W_FB_R3_11", %"dpt_trunk_com_y"
  %"PT_trunk_com_y" = fadd double %".1747", %".1748"
  %".1750" = fmul double %"W_FB_R2_22", %"d_trunk_com_z"
  %".1751" = fadd double %"q_FB_T3", %".1750"
  %".1752" = fmul double %"W_FB_R3_20", %"d_trunk_com_x"
  %".1753" = fadd double %".1751", %".1752"
  %".1754" = fmul double %"W_FB_R3_21", %"dpt_trunk_com_y"
  %"PT_trunk_com_z" = fadd double %".1753", %".1754"
  %".1756" = fmul double %"OMp_FB_R3_y", %"d_trunk_com_z"
  %".1757" = fmul double %"OM_FB_R3_z", %"dpt_trunk_com_y"
  %"WD_trunk_com_x" = fsub double %".1756", %".1757"
  %".1759" = fmul double %"OM_FB_R3_z", %"d_trunk_com_x"
  %".1760" = fmul double %"OMp_FB_R3_x", %"d_trunk_com_z"
  %"WD_trunk_com_y" = fsub double %".1759", %".1760"
  %".1762" = fmul double %"OMp_FB_R3_x", %"dpt_trunk_com_y"
  %".1763" = fmul double %"OMp_FB_R3_y", %"d_trunk_com_x"
  %"WD_trunk_com_z" = fsub double %".1762", %".1763"
  %".1765" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1766" = fmul double %"S_FB_R2", %".1765"
  %".1767" = fadd double %"V_FB_R3_x", %"WD_trunk_com_x"
  %".1768" = fmul double %"W_FB_R3_00", %".1767"
  %".1769" = fadd double %".1766", %".1768"
  %".1770" = fadd double %"V_FB_R3_y", %"WD_trunk_com_y"
  %".1771" = fmul double %"W_FB_R3_01", %".1770"
  %"V_0_23" = fadd double %".1769", %".1771"
  %".1773" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1774" = fmul double %"W_FB_R2_12", %".1773"
  %".1775" = fadd double %"V_FB_R3_x", %"WD_trunk_com_x"
  %".1776" = fmul double %"W_FB_R3_10", %".1775"
  %".1777" = fadd double %".1774", %".1776"
  %".1778" = fadd double %"V_FB_R3_y", %"WD_trunk_com_y"
  %".1779" = fmul double %"W_FB_R3_11", %".1778"
  %"V_1_23" = fadd double %".1777", %".1779"
  %".1781" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1782" = fmul double %"W_FB_R2_22", %".1781"
  %".1783" = fadd double %"V_FB_R3_x", %"WD_trunk_com_x"
  %".1784" = fmul double %"W_FB_R3_20", %".1783"
  %".1785" = fadd double %".1782", %".1784"
  %".1786" = fadd double %"V_FB_R3_y", %"WD_trunk_com_y"
  %".1787" = fmul double %"W_FB_R3_21", %".1786"
  %"V_2_23" = fadd double %".1785", %".1787"
  %".1789" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1790" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1791" = fadd double %".1789", %".1790"
  %".1792" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_23" = fadd double %".1791", %".1792"
  %".1794" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1795" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1796" = fadd double %".1794", %".1795"
  %".1797" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_23" = fadd double %".1796", %".1797"
  %".1799" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1800" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1801" = fadd double %".1799", %".1800"
  %".1802" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_23" = fadd double %".1801", %".1802"
  %".1804" = getelementptr inbounds double, double* %"params", i64 420
  %"dpt_r_neck_x" = load double, double* %".1804"
  %"d_r_neck_x" = fadd double %"d_DWL_x", %"dpt_r_neck_x"
  %".1807" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1808" = getelementptr inbounds double, double* %"params", i64 422
  %"dpt_r_neck_z" = load double, double* %".1808"
  %"d_r_neck_z" = fadd double %".1807", %"dpt_r_neck_z"
  %".1811" = fmul double %"S_FB_R2", %"d_r_neck_z"
  %".1812" = fadd double %"q_FB_T1", %".1811"
  %".1813" = fmul double %"W_FB_R3_00", %"d_r_neck_x"
  %".1814" = fadd double %".1812", %".1813"
  %".1815" = getelementptr inbounds double, double* %"params", i64 421
  %"dpt_r_neck_y" = load double, double* %".1815"
  %".1817" = fmul double %"W_FB_R3_01", %"dpt_r_neck_y"
  %"PT_r_neck_x" = fadd double %".1814", %".1817"
  %".1819" = fmul double %"W_FB_R2_12", %"d_r_neck_z"
  %".1820" = fadd double %"q_FB_T2", %".1819"
  %".1821" = fmul double %"W_FB_R3_10", %"d_r_neck_x"
  %".1822" = fadd double %".1820", %".1821"
  %".1823" = fmul double %"W_FB_R3_11", %"dpt_r_neck_y"
  %"PT_r_neck_y" = fadd double %".1822", %".1823"
  %".1825" = fmul double %"W_FB_R2_22", %"d_r_neck_z"
  %".1826" = fadd double %"q_FB_T3", %".1825"
  %".1827" = fmul double %"W_FB_R3_20", %"d_r_neck_x"
  %".1828" = fadd double %".1826", %".1827"
  %".1829" = fmul double %"W_FB_R3_21", %"dpt_r_neck_y"
  %"PT_r_neck_z" = fadd double %".1828", %".1829"
  %".1831" = fmul double %"OMp_FB_R3_y", %"d_r_neck_z"
  %".1832" = fmul double %"OM_FB_R3_z", %"dpt_r_neck_y"
  %"WD_r_neck_x" = fsub double %".1831", %".1832"
  %".1834" = fmul double %"OM_FB_R3_z", %"d_r_neck_x"
  %".1835" = fmul double %"OMp_FB_R3_x", %"d_r_neck_z"
  %"WD_r_neck_y" = fsub double %".1834", %".1835"
  %".1837" = fmul double %"OMp_FB_R3_x", %"dpt_r_neck_y"
  %".1838" = fmul double %"OMp_FB_R3_y", %"d_r_neck_x"
  %"WD_r_neck_z" = fsub double %".1837", %".1838"
  %".1840" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1841" = fmul double %"S_FB_R2", %".1840"
  %".1842" = fadd double %"V_FB_R3_x", %"WD_r_neck_x"
  %".1843" = fmul double %"W_FB_R3_00", %".1842"
  %".1844" = fadd double %".1841", %".1843"
  %".1845" = fadd double %"V_FB_R3_y", %"WD_r_neck_y"
  %".1846" = fmul double %"W_FB_R3_01", %".1845"
  %"V_0_24" = fadd double %".1844", %".1846"
  %".1848" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1849" = fmul double %"W_FB_R2_12", %".1848"
  %".1850" = fadd double %"V_FB_R3_x", %"WD_r_neck_x"
  %".1851" = fmul double %"W_FB_R3_10", %".1850"
  %".1852" = fadd double %".1849", %".1851"
  %".1853" = fadd double %"V_FB_R3_y", %"WD_r_neck_y"
  %".1854" = fmul double %"W_FB_R3_11", %".1853"
  %"V_1_24" = fadd double %".1852", %".1854"
  %".1856" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1857" = fmul double %"W_FB_R2_22", %".1856"
  %".1858" = fadd double %"V_FB_R3_x", %"WD_r_neck_x"
  %".1859" = fmul double %"W_FB_R3_20", %".1858"
  %".1860" = fadd double %".1857", %".1859"
  %".1861" = fadd double %"V_FB_R3_y", %"WD_r_neck_y"
  %".1862" = fmul double %"W_FB_R3_21", %".1861"
  %"V_2_24" = fadd double %".1860", %".1862"
  %".1864" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1865" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1866" = fadd double %".1864", %".1865"
  %".1867" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_24" = fadd double %".1866", %".1867"
  %".1869" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1870" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1871" = fadd double %".1869", %".1870"
  %".1872" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_24" = fadd double %".1871", %".1872"
  %".1874" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1875" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1876" = fadd double %".1874", %".1875"
  %".1877" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_24" = fadd double %".1876", %".1877"
  %".1879" = getelementptr inbounds double, double* %"params", i64 423
  %"dpt_l_neck_x" = load double, double* %".1879"
  %"d_l_neck_x" = fadd double %"d_DWL_x", %"dpt_l_neck_x"
  %".1882" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1883" = getelementptr inbounds double, double* %"params", i64 425
  %"dpt_l_neck_z" = load double, double* %".1883"
  %"d_l_neck_z" = fadd double %".1882", %"dpt_l_neck_z"
  %".1886" = fmul double %"S_FB_R2", %"d_l_neck_z"
  %".1887" = fadd double %"q_FB_T1", %".1886"
  %".1888" = fmul double %"W_FB_R3_00", %"d_l_neck_x"
  %".1889" = fadd double %".1887", %".1888"
  %".1890" = getelementptr inbounds double, double* %"params", i64 424
  %"dpt_l_neck_y" = load double, double* %".1890"
  %".1892" = fmul double %"W_FB_R3_01", %"dpt_l_neck_y"
  %"PT_l_neck_x" = fadd double %".1889", %".1892"
  %".1894" = fmul double %"W_FB_R2_12", %"d_l_neck_z"
  %".1895" = fadd double %"q_FB_T2", %".1894"
  %".1896" = fmul double %"W_FB_R3_10", %"d_l_neck_x"
  %".1897" = fadd double %".1895", %".1896"
  %".1898" = fmul double %"W_FB_R3_11", %"dpt_l_neck_y"
  %"PT_l_neck_y" = fadd double %".1897", %".1898"
  %".1900" = fmul double %"W_FB_R2_22", %"d_l_neck_z"
  %".1901" = fadd double %"q_FB_T3", %".1900"
  %".1902" = fmul double %"W_FB_R3_20", %"d_l_neck_x"
  %".1903" = fadd double %".1901", %".1902"
  %".1904" = fmul double %"W_FB_R3_21", %"dpt_l_neck_y"
  %"PT_l_neck_z" = fadd double %".1903", %".1904"
  %".1906" = fmul double %"OMp_FB_R3_y", %"d_l_neck_z"
  %".1907" = fmul double %"OM_FB_R3_z", %"dpt_l_neck_y"
  %"WD_l_neck_x" = fsub double %".1906", %".1907"
  %".1909" = fmul double %"OM_FB_R3_z", %"d_l_neck_x"
  %".1910" = fmul double %"OMp_FB_R3_x", %"d_l_neck_z"
  %"WD_l_neck_y" = fsub double %".1909", %".1910"
  %".1912" = fmul double %"OMp_FB_R3_x", %"dpt_l_neck_y"
  %".1913" = fmul double %"OMp_FB_R3_y", %"d_l_neck_x"
  %"WD_l_neck_z" = fsub double %".1912", %".1913"
  %".1915" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1916" = fmul double %"S_FB_R2", %".1915"
  %".1917" = fadd double %"V_FB_R3_x", %"WD_l_neck_x"
  %".1918" = fmul double %"W_FB_R3_00", %".1917"
  %".1919" = fadd double %".1916", %".1918"
  %".1920" = fadd double %"V_FB_R3_y", %"WD_l_neck_y"
  %".1921" = fmul double %"W_FB_R3_01", %".1920"
  %"V_0_25" = fadd double %".1919", %".1921"
  %".1923" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1924" = fmul double %"W_FB_R2_12", %".1923"
  %".1925" = fadd double %"V_FB_R3_x", %"WD_l_neck_x"
  %".1926" = fmul double %"W_FB_R3_10", %".1925"
  %".1927" = fadd double %".1924", %".1926"
  %".1928" = fadd double %"V_FB_R3_y", %"WD_l_neck_y"
  %".1929" = fmul double %"W_FB_R3_11", %".1928"
  %"V_1_25" = fadd double %".1927", %".1929"
  %".1931" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1932" = fmul double %"W_FB_R2_22", %".1931"
  %".1933" = fadd double %"V_FB_R3_x", %"WD_l_neck_x"
  %".1934" = fmul double %"W_FB_R3_20", %".1933"
  %".1935" = fadd double %".1932", %".1934"
  %".1936" = fadd double %"V_FB_R3_y", %"WD_l_neck_y"
  %".1937" = fmul double %"W_FB_R3_21", %".1936"
  %"V_2_25" = fadd double %".1935", %".1937"
  %".1939" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1940" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1941" = fadd double %".1939", %".1940"
  %".1942" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_25" = fadd double %".1941", %".1942"
  %".1944" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1945" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1946" = fadd double %".1944", %".1945"
  %".1947" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_25" = fadd double %".1946", %".1947"
  %".1949" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1950" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1951" = fadd double %".1949", %".1950"
  %".1952" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_25" = fadd double %".1951", %".1952"
  %".1954" = getelementptr inbounds double, double* %"params", i64 426
  %"dpt_r_rope_fixed_x" = load double, double* %".1954"
  %".1956" = getelementptr inbounds double, double* %"params", i64 427
  %"dpt_r_rope_fixed_y" = load double, double* %".1956"
  %".1958" = getelementptr inbounds double, double* %"params", i64 428
  %"dpt_r_rope_fixed_z" = load double, double* %".1958"
  %".1960" = getelementptr inbounds double, double* %"params", i64 429
  %"dpt_l_rope_fixed_x" = load double, double* %".1960"
  %".1962" = getelementptr inbounds double, double* %"params", i64 430
  %"dpt_l_rope_fixed_y" = load double, double* %".1962"
  %".1964" = getelementptr inbounds double, double* %"params", i64 431
  %"dpt_l_rope_fixed_z" = load double, double* %".1964"
  %".1966" = getelementptr inbounds double, double* %"P", i64 0
  store double %"PT_r_heel_x", double* %".1966"
  %".1968" = getelementptr inbounds double, double* %"P", i64 1
  store double %"PT_r_heel_y", double* %".1968"
  %".1970" = getelementptr inbounds double, double* %"P", i64 2
  store double %"PT_r_heel_z", double* %".1970"
  %".1972" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".1972"
  %".1974" = getelementptr inbounds double, double* %"V", i64 1
  store double %"V_1", double* %".1974"
  %".1976" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".1976"
  %".1978" = getelementptr inbounds double, double* %"OM", i64 0
  store double %"OM_0", double* %".1978"
  %".1980" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"OM_1", double* %".1980"
  %".1982" = getelementptr inbounds double, double* %"OM", i64 2
  store double %"OM_2", double* %".1982"
  %".1984" = getelementptr inbounds double, double* %"R", i64 0
  store double %"W_RAnkSag_00", double* %".1984"
  %".1986" = getelementptr inbounds double, double* %"R", i64 1
  store double %"W_FB_R3_01", double* %".1986"
  %".1988" = getelementptr inbounds double, double* %"R", i64 2
  store double %"W_RAnkSag_02", double* %".1988"
  %".1990" = getelementptr inbounds double, double* %"R", i64 3
  store double %"W_RAnkSag_10", double* %".1990"
  %".1992" = getelementptr inbounds double, double* %"R", i64 4
  store double %"W_FB_R3_11", double* %".1992"
  %".1994" = getelementptr inbounds double, double* %"R", i64 5
  store double %"W_RAnkSag_12", double* %".1994"
  %".1996" = getelementptr inbounds double, double* %"R", i64 6
  store double %"W_RAnkSag_20", double* %".1996"
  %".1998" = getelementptr inbounds double, double* %"R", i64 7
  store double %"W_FB_R3_21", double* %".1998"
  %".2000" = getelementptr inbounds double, double* %"R", i64 8
  store double %"W_RAnkSag_22", double* %".2000"
  %".2002" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_r_ball_x", double* %".2002"
  %".2004" = getelementptr inbounds double, double* %"P", i64 4
  store double %"PT_r_ball_y", double* %".2004"
  %".2006" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_r_ball_z", double* %".2006"
  %".2008" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".2008"
  %".2010" = getelementptr inbounds double, double* %"V", i64 4
  store double %"V_1_2", double* %".2010"
  %".2012" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".2012"
  %".2014" = getelementptr inbounds double, double* %"OM", i64 3
  store double %"OM_0_2", double* %".2014"
  %".2016" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"OM_1_2", double* %".2016"
  %".2018" = getelementptr inbounds double, double* %"OM", i64 5
  store double %"OM_2_2", double* %".2018"
  %".2020" = getelementptr inbounds double, double* %"R", i64 9
  store double %"W_RAnkSag_00", double* %".2020"
  %".2022" = getelementptr inbounds double, double* %"R", i64 10
  store double %"W_FB_R3_01", double* %".2022"
  %".2024" = getelementptr inbounds double, double* %"R", i64 11
  store double %"W_RAnkSag_02", double* %".2024"
  %".2026" = getelementptr inbounds double, double* %"R", i64 12
  store double %"W_RAnkSag_10", double* %".2026"
  %".2028" = getelementptr inbounds double, double* %"R", i64 13
  store double %"W_FB_R3_11", double* %".2028"
  %".2030" = getelementptr inbounds double, double* %"R", i64 14
  store double %"W_RAnkSag_12", double* %".2030"
  %".2032" = getelementptr inbounds double, double* %"R", i64 15
  store double %"W_RAnkSag_20", double* %".2032"
  %".2034" = getelementptr inbounds double, double* %"R", i64 16
  store double %"W_FB_R3_21", double* %".2034"
  %".2036" = getelementptr inbounds double, double* %"R", i64 17
  store double %"W_RAnkSag_22", double* %".2036"
  %".2038" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_r_sole_front_left_x", double* %".2038"
  %".2040" = getelementptr inbounds double, double* %"P", i64 7
  store double %"PT_r_sole_front_left_y", double* %".2040"
  %".2042" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_r_sole_front_left_z", double* %".2042"
  %".2044" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".2044"
  %".2046" = getelementptr inbounds double, double* %"V", i64 7
  store double %"V_1_3", double* %".2046"
  %".2048" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".2048"
  %".2050" = getelementptr inbounds double, double* %"OM", i64 6
  store double %"OM_0_3", double* %".2050"
  %".2052" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"OM_1_3", double* %".2052"
  %".2054" = getelementptr inbounds double, double* %"OM", i64 8
  store double %"OM_2_3", double* %".2054"
  %".2056" = getelementptr inbounds double, double* %"R", i64 18
  store double %"W_RAnkSag_00", double* %".2056"
  %".2058" = getelementptr inbounds double, double* %"R", i64 19
  store double %"W_FB_R3_01", double* %".2058"
  %".2060" = getelementptr inbounds double, double* %"R", i64 20
  store double %"W_RAnkSag_02", double* %".2060"
  %".2062" = getelementptr inbounds double, double* %"R", i64 21
  store double %"W_RAnkSag_10", double* %".2062"
  %".2064" = getelementptr inbounds double, double* %"R", i64 22
  store double %"W_FB_R3_11", double* %".2064"
  %".2066" = getelementptr inbounds double, double* %"R", i64 23
  store double %"W_RAnkSag_12", double* %".2066"
  %".2068" = getelementptr inbounds double, double* %"R", i64 24
  store double %"W_RAnkSag_20", double* %".2068"
  %".2070" = getelementptr inbounds double, double* %"R", i64 25
  store double %"W_FB_R3_21", double* %".2070"
  %".2072" = getelementptr inbounds double, double* %"R", i64 26
  store double %"W_RAnkSag_22", double* %".2072"
  %".2074" = getelementptr inbounds double, double* %"P", i64 9
  store double %"PT_r_sole_front_right_x", double* %".2074"
  %".2076" = getelementptr inbounds double, double* %"P", i64 10
  store double %"PT_r_sole_front_right_y", double* %".2076"
  %".2078" = getelementptr inbounds double, double* %"P", i64 11
  store double %"PT_r_sole_front_right_z", double* %".2078"
  %".2080" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".2080"
  %".2082" = getelementptr inbounds double, double* %"V", i64 10
  store double %"V_1_4", double* %".2082"
  %".2084" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".2084"
  %".2086" = getelementptr inbounds double, double* %"OM", i64 9
  store double %"OM_0_4", double* %".2086"
  %".2088" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_1_4", double* %".2088"
  %".2090" = getelementptr inbounds double, double* %"OM", i64 11
  store double %"OM_2_4", double* %".2090"
  %".2092" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RAnkSag_00", double* %".2092"
  %".2094" = getelementptr inbounds double, double* %"R", i64 28
  store double %"W_FB_R3_01", double* %".2094"
  %".2096" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RAnkSag_02", double* %".2096"
  %".2098" = getelementptr inbounds double, double* %"R", i64 30
  store double %"W_RAnkSag_10", double* %".2098"
  %".2100" = getelementptr inbounds double, double* %"R", i64 31
  store double %"W_FB_R3_11", double* %".2100"
  %".2102" = getelementptr inbounds double, double* %"R", i64 32
  store double %"W_RAnkSag_12", double* %".2102"
  %".2104" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RAnkSag_20", double* %".2104"
  %".2106" = getelementptr inbounds double, double* %"R", i64 34
  store double %"W_FB_R3_21", double* %".2106"
  %".2108" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RAnkSag_22", double* %".2108"
  %".2110" = getelementptr inbounds double, double* %"P", i64 12
  store double %"PT_r_sole_back_left_x", double* %".2110"
  %".2112" = getelementptr inbounds double, double* %"P", i64 13
  store double %"PT_r_sole_back_left_y", double* %".2112"
  %".2114" = getelementptr inbounds double, double* %"P", i64 14
  store double %"PT_r_sole_back_left_z", double* %".2114"
  %".2116" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".2116"
  %".2118" = getelementptr inbounds double, double* %"V", i64 13
  store double %"V_1_5", double* %".2118"
  %".2120" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".2120"
  %".2122" = getelementptr inbounds double, double* %"OM", i64 12
  store double %"OM_0_5", double* %".2122"
  %".2124" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_1_5", double* %".2124"
  %".2126" = getelementptr inbounds double, double* %"OM", i64 14
  store double %"OM_2_5", double* %".2126"
  %".2128" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RAnkSag_00", double* %".2128"
  %".2130" = getelementptr inbounds double, double* %"R", i64 37
  store double %"W_FB_R3_01", double* %".2130"
  %".2132" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RAnkSag_02", double* %".2132"
  %".2134" = getelementptr inbounds double, double* %"R", i64 39
  store double %"W_RAnkSag_10", double* %".2134"
  %".2136" = getelementptr inbounds double, double* %"R", i64 40
  store double %"W_FB_R3_11", double* %".2136"
  %".2138" = getelementptr inbounds double, double* %"R", i64 41
  store double %"W_RAnkSag_12", double* %".2138"
  %".2140" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RAnkSag_20", double* %".2140"
  %".2142" = getelementptr inbounds double, double* %"R", i64 43
  store double %"W_FB_R3_21", double* %".2142"
  %".2144" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RAnkSag_22", double* %".2144"
  %".2146" = getelementptr inbounds double, double* %"P", i64 15
  store double %"PT_r_sole_back_right_x", double* %".2146"
  %".2148" = getelementptr inbounds double, double* %"P", i64 16
  store double %"PT_r_sole_back_right_y", double* %".2148"
  %".2150" = getelementptr inbounds double, double* %"P", i64 17
  store double %"PT_r_sole_back_right_z", double* %".2150"
  %".2152" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".2152"
  %".2154" = getelementptr inbounds double, double* %"V", i64 16
  store double %"V_1_6", double* %".2154"
  %".2156" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".2156"
  %".2158" = getelementptr inbounds double, double* %"OM", i64 15
  store double %"OM_0_6", double* %".2158"
  %".2160" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_1_6", double* %".2160"
  %".2162" = getelementptr inbounds double, double* %"OM", i64 17
  store double %"OM_2_6", double* %".2162"
  %".2164" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".2164"
  %".2166" = getelementptr inbounds double, double* %"R", i64 46
  store double %"W_FB_R3_01", double* %".2166"
  %".2168" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".2168"
  %".2170" = getelementptr inbounds double, double* %"R", i64 48
  store double %"W_RAnkSag_10", double* %".2170"
  %".2172" = getelementptr inbounds double, double* %"R", i64 49
  store double %"W_FB_R3_11", double* %".2172"
  %".2174" = getelementptr inbounds double, double* %"R", i64 50
  store double %"W_RAnkSag_12", double* %".2174"
  %".2176" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".2176"
  %".2178" = getelementptr inbounds double, double* %"R", i64 52
  store double %"W_FB_R3_21", double* %".2178"
  %".2180" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".2180"
  %".2182" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_sole_x", double* %".2182"
  %".2184" = getelementptr inbounds double, double* %"P", i64 19
  store double %"PT_r_sole_y", double* %".2184"
  %".2186" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_sole_z", double* %".2186"
  %".2188" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".2188"
  %".2190" = getelementptr inbounds double, double* %"V", i64 19
  store double %"V_1_7", double* %".2190"
  %".2192" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".2192"
  %".2194" = getelementptr inbounds double, double* %"OM", i64 18
  store double %"OM_0_7", double* %".2194"
  %".2196" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_1_7", double* %".2196"
  %".2198" = getelementptr inbounds double, double* %"OM", i64 20
  store double %"OM_2_7", double* %".2198"
  %".2200" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".2200"
  %".2202" = getelementptr inbounds double, double* %"R", i64 55
  store double %"W_FB_R3_01", double* %".2202"
  %".2204" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".2204"
  %".2206" = getelementptr inbounds double, double* %"R", i64 57
  store double %"W_RAnkSag_10", double* %".2206"
  %".2208" = getelementptr inbounds double, double* %"R", i64 58
  store double %"W_FB_R3_11", double* %".2208"
  %".2210" = getelementptr inbounds double, double* %"R", i64 59
  store double %"W_RAnkSag_12", double* %".2210"
  %".2212" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".2212"
  %".2214" = getelementptr inbounds double, double* %"R", i64 61
  store double %"W_FB_R3_21", double* %".2214"
  %".2216" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".2216"
  %".2218" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_leg_ft_x", double* %".2218"
  %".2220" = getelementptr inbounds double, double* %"P", i64 22
  store double %"PT_r_leg_ft_y", double* %".2220"
  %".2222" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_leg_ft_z", double* %".2222"
  %".2224" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".2224"
  %".2226" = getelementptr inbounds double, double* %"V", i64 22
  store double %"V_1_8", double* %".2226"
  %".2228" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".2228"
  %".2230" = getelementptr inbounds double, double* %"OM", i64 21
  store double %"OM_0_8", double* %".2230"
  %".2232" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_1_8", double* %".2232"
  %".2234" = getelementptr inbounds double, double* %"OM", i64 23
  store double %"OM_2_8", double* %".2234"
  %".2236" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".2236"
  %".2238" = getelementptr inbounds double, double* %"R", i64 64
  store double %"W_FB_R3_01", double* %".2238"
  %".2240" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".2240"
  %".2242" = getelementptr inbounds double, double* %"R", i64 66
  store double %"W_RAnkSag_10", double* %".2242"
  %".2244" = getelementptr inbounds double, double* %"R", i64 67
  store double %"W_FB_R3_11", double* %".2244"
  %".2246" = getelementptr inbounds double, double* %"R", i64 68
  store double %"W_RAnkSag_12", double* %".2246"
  %".2248" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".2248"
  %".2250" = getelementptr inbounds double, double* %"R", i64 70
  store double %"W_FB_R3_21", double* %".2250"
  %".2252" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".2252"
  %".2254" = getelementptr inbounds double, double* %"P", i64 24
  store double %"P_RAnkSag_x", double* %".2254"
  %".2256" = getelementptr inbounds double, double* %"P", i64 25
  store double %"P_RAnkSag_y", double* %".2256"
  %".2258" = getelementptr inbounds double, double* %"P", i64 26
  store double %"P_RAnkSag_z", double* %".2258"
  %".2260" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".2260"
  %".2262" = getelementptr inbounds double, double* %"V", i64 25
  store double %"V_1_9", double* %".2262"
  %".2264" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".2264"
  %".2266" = getelementptr inbounds double, double* %"OM", i64 24
  store double %"OM_0_9", double* %".2266"
  %".2268" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_1_9", double* %".2268"
  %".2270" = getelementptr inbounds double, double* %"OM", i64 26
  store double %"OM_2_9", double* %".2270"
  %".2272" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".2272"
  %".2274" = getelementptr inbounds double, double* %"R", i64 73
  store double %"W_FB_R3_01", double* %".2274"
  %".2276" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".2276"
  %".2278" = getelementptr inbounds double, double* %"R", i64 75
  store double %"W_RAnkSag_10", double* %".2278"
  %".2280" = getelementptr inbounds double, double* %"R", i64 76
  store double %"W_FB_R3_11", double* %".2280"
  %".2282" = getelementptr inbounds double, double* %"R", i64 77
  store double %"W_RAnkSag_12", double* %".2282"
  %".2284" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".2284"
  %".2286" = getelementptr inbounds double, double* %"R", i64 79
  store double %"W_FB_R3_21", double* %".2286"
  %".2288" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".2288"
  %".2290" = getelementptr inbounds double, double* %"P", i64 27
  store double %"PT_l_heel_x", double* %".2290"
  %".2292" = getelementptr inbounds double, double* %"P", i64 28
  store double %"PT_l_heel_y", double* %".2292"
  %".2294" = getelementptr inbounds double, double* %"P", i64 29
  store double %"PT_l_heel_z", double* %".2294"
  %".2296" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".2296"
  %".2298" = getelementptr inbounds double, double* %"V", i64 28
  store double %"V_1_10", double* %".2298"
  %".2300" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".2300"
  %".2302" = getelementptr inbounds double, double* %"OM", i64 27
  store double %"OM_0_10", double* %".2302"
  %".2304" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_1_10", double* %".2304"
  %".2306" = getelementptr inbounds double, double* %"OM", i64 29
  store double %"OM_2_10", double* %".2306"
  %".2308" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LAnkSag_00", double* %".2308"
  %".2310" = getelementptr inbounds double, double* %"R", i64 82
  store double %"W_FB_R3_01", double* %".2310"
  %".2312" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LAnkSag_02", double* %".2312"
  %".2314" = getelementptr inbounds double, double* %"R", i64 84
  store double %"W_LAnkSag_10", double* %".2314"
  %".2316" = getelementptr inbounds double, double* %"R", i64 85
  store double %"W_FB_R3_11", double* %".2316"
  %".2318" = getelementptr inbounds double, double* %"R", i64 86
  store double %"W_LAnkSag_12", double* %".2318"
  %".2320" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LAnkSag_20", double* %".2320"
  %".2322" = getelementptr inbounds double, double* %"R", i64 88
  store double %"W_FB_R3_21", double* %".2322"
  %".2324" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LAnkSag_22", double* %".2324"
  %".2326" = getelementptr inbounds double, double* %"P", i64 30
  store double %"PT_l_ball_x", double* %".2326"
  %".2328" = getelementptr inbounds double, double* %"P", i64 31
  store double %"PT_l_ball_y", double* %".2328"
  %".2330" = getelementptr inbounds double, double* %"P", i64 32
  store double %"PT_l_ball_z", double* %".2330"
  %".2332" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".2332"
  %".2334" = getelementptr inbounds double, double* %"V", i64 31
  store double %"V_1_11", double* %".2334"
  %".2336" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".2336"
  %".2338" = getelementptr inbounds double, double* %"OM", i64 30
  store double %"OM_0_11", double* %".2338"
  %".2340" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_1_11", double* %".2340"
  %".2342" = getelementptr inbounds double, double* %"OM", i64 32
  store double %"OM_2_11", double* %".2342"
  %".2344" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LAnkSag_00", double* %".2344"
  %".2346" = getelementptr inbounds double, double* %"R", i64 91
  store double %"W_FB_R3_01", double* %".2346"
  %".2348" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LAnkSag_02", double* %".2348"
  %".2350" = getelementptr inbounds double, double* %"R", i64 93
  store double %"W_LAnkSag_10", double* %".2350"
  %".2352" = getelementptr inbounds double, double* %"R", i64 94
  store double %"W_FB_R3_11", double* %".2352"
  %".2354" = getelementptr inbounds double, double* %"R", i64 95
  store double %"W_LAnkSag_12", double* %".2354"
  %".2356" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LAnkSag_20", double* %".2356"
  %".2358" = getelementptr inbounds double, double* %"R", i64 97
  store double %"W_FB_R3_21", double* %".2358"
  %".2360" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LAnkSag_22", double* %".2360"
  %".2362" = getelementptr inbounds double, double* %"P", i64 33
  store double %"PT_l_sole_front_left_x", double* %".2362"
  %".2364" = getelementptr inbounds double, double* %"P", i64 34
  store double %"PT_l_sole_front_left_y", double* %".2364"
  %".2366" = getelementptr inbounds double, double* %"P", i64 35
  store double %"PT_l_sole_front_left_z", double* %".2366"
  %".2368" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".2368"
  %".2370" = getelementptr inbounds double, double* %"V", i64 34
  store double %"V_1_12", double* %".2370"
  %".2372" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".2372"
  %".2374" = getelementptr inbounds double, double* %"OM", i64 33
  store double %"OM_0_12", double* %".2374"
  %".2376" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_1_12", double* %".2376"
  %".2378" = getelementptr inbounds double, double* %"OM", i64 35
  store double %"OM_2_12", double* %".2378"
  %".2380" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".2380"
  %".2382" = getelementptr inbounds double, double* %"R", i64 100
  store double %"W_FB_R3_01", double* %".2382"
  %".2384" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".2384"
  %".2386" = getelementptr inbounds double, double* %"R", i64 102
  store double %"W_LAnkSag_10", double* %".2386"
  %".2388" = getelementptr inbounds double, double* %"R", i64 103
  store double %"W_FB_R3_11", double* %".2388"
  %".2390" = getelementptr inbounds double, double* %"R", i64 104
  store double %"W_LAnkSag_12", double* %".2390"
  %".2392" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".2392"
  %".2394" = getelementptr inbounds double, double* %"R", i64 106
  store double %"W_FB_R3_21", double* %".2394"
  %".2396" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".2396"
  %".2398" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_sole_front_right_x", double* %".2398"
  %".2400" = getelementptr inbounds double, double* %"P", i64 37
  store double %"PT_l_sole_front_right_y", double* %".2400"
  %".2402" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_sole_front_right_z", double* %".2402"
  %".2404" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".2404"
  %".2406" = getelementptr inbounds double, double* %"V", i64 37
  store double %"V_1_13", double* %".2406"
  %".2408" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".2408"
  %".2410" = getelementptr inbounds double, double* %"OM", i64 36
  store double %"OM_0_13", double* %".2410"
  %".2412" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_1_13", double* %".2412"
  %".2414" = getelementptr inbounds double, double* %"OM", i64 38
  store double %"OM_2_13", double* %".2414"
  %".2416" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".2416"
  %".2418" = getelementptr inbounds double, double* %"R", i64 109
  store double %"W_FB_R3_01", double* %".2418"
  %".2420" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".2420"
  %".2422" = getelementptr inbounds double, double* %"R", i64 111
  store double %"W_LAnkSag_10", double* %".2422"
  %".2424" = getelementptr inbounds double, double* %"R", i64 112
  store double %"W_FB_R3_11", double* %".2424"
  %".2426" = getelementptr inbounds double, double* %"R", i64 113
  store double %"W_LAnkSag_12", double* %".2426"
  %".2428" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".2428"
  %".2430" = getelementptr inbounds double, double* %"R", i64 115
  store double %"W_FB_R3_21", double* %".2430"
  %".2432" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".2432"
  %".2434" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_sole_back_left_x", double* %".2434"
  %".2436" = getelementptr inbounds double, double* %"P", i64 40
  store double %"PT_l_sole_back_left_y", double* %".2436"
  %".2438" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_sole_back_left_z", double* %".2438"
  %".2440" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".2440"
  %".2442" = getelementptr inbounds double, double* %"V", i64 40
  store double %"V_1_14", double* %".2442"
  %".2444" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".2444"
  %".2446" = getelementptr inbounds double, double* %"OM", i64 39
  store double %"OM_0_14", double* %".2446"
  %".2448" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_1_14", double* %".2448"
  %".2450" = getelementptr inbounds double, double* %"OM", i64 41
  store double %"OM_2_14", double* %".2450"
  %".2452" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".2452"
  %".2454" = getelementptr inbounds double, double* %"R", i64 118
  store double %"W_FB_R3_01", double* %".2454"
  %".2456" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".2456"
  %".2458" = getelementptr inbounds double, double* %"R", i64 120
  store double %"W_LAnkSag_10", double* %".2458"
  %".2460" = getelementptr inbounds double, double* %"R", i64 121
  store double %"W_FB_R3_11", double* %".2460"
  %".2462" = getelementptr inbounds double, double* %"R", i64 122
  store double %"W_LAnkSag_12", double* %".2462"
  %".2464" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".2464"
  %".2466" = getelementptr inbounds double, double* %"R", i64 124
  store double %"W_FB_R3_21", double* %".2466"
  %".2468" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".2468"
  %".2470" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_back_right_x", double* %".2470"
  %".2472" = getelementptr inbounds double, double* %"P", i64 43
  store double %"PT_l_sole_back_right_y", double* %".2472"
  %".2474" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_back_right_z", double* %".2474"
  %".2476" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".2476"
  %".2478" = getelementptr inbounds double, double* %"V", i64 43
  store double %"V_1_15", double* %".2478"
  %".2480" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".2480"
  %".2482" = getelementptr inbounds double, double* %"OM", i64 42
  store double %"OM_0_15", double* %".2482"
  %".2484" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_1_15", double* %".2484"
  %".2486" = getelementptr inbounds double, double* %"OM", i64 44
  store double %"OM_2_15", double* %".2486"
  %".2488" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".2488"
  %".2490" = getelementptr inbounds double, double* %"R", i64 127
  store double %"W_FB_R3_01", double* %".2490"
  %".2492" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".2492"
  %".2494" = getelementptr inbounds double, double* %"R", i64 129
  store double %"W_LAnkSag_10", double* %".2494"
  %".2496" = getelementptr inbounds double, double* %"R", i64 130
  store double %"W_FB_R3_11", double* %".2496"
  %".2498" = getelementptr inbounds double, double* %"R", i64 131
  store double %"W_LAnkSag_12", double* %".2498"
  %".2500" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".2500"
  %".2502" = getelementptr inbounds double, double* %"R", i64 133
  store double %"W_FB_R3_21", double* %".2502"
  %".2504" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".2504"
  %".2506" = getelementptr inbounds double, double* %"P", i64 45
  store double %"PT_l_sole_x", double* %".2506"
  %".2508" = getelementptr inbounds double, double* %"P", i64 46
  store double %"PT_l_sole_y", double* %".2508"
  %".2510" = getelementptr inbounds double, double* %"P", i64 47
  store double %"PT_l_sole_z", double* %".2510"
  %".2512" = getelementptr inbounds double, double* %"V", i64 45
  store double %"V_0_16", double* %".2512"
  %".2514" = getelementptr inbounds double, double* %"V", i64 46
  store double %"V_1_16", double* %".2514"
  %".2516" = getelementptr inbounds double, double* %"V", i64 47
  store double %"V_2_16", double* %".2516"
  %".2518" = getelementptr inbounds double, double* %"OM", i64 45
  store double %"OM_0_16", double* %".2518"
  %".2520" = getelementptr inbounds double, double* %"OM", i64 46
  store double %"OM_1_16", double* %".2520"
  %".2522" = getelementptr inbounds double, double* %"OM", i64 47
  store double %"OM_2_16", double* %".2522"
  %".2524" = getelementptr inbounds double, double* %"R", i64 135
  store double %"W_LAnkSag_00", double* %".2524"
  %".2526" = getelementptr inbounds double, double* %"R", i64 136
  store double %"W_FB_R3_01", double* %".2526"
  %".2528" = getelementptr inbounds double, double* %"R", i64 137
  store double %"W_LAnkSag_02", double* %".2528"
  %".2530" = getelementptr inbounds double, double* %"R", i64 138
  store double %"W_LAnkSag_10", double* %".2530"
  %".2532" = getelementptr inbounds double, double* %"R", i64 139
  store double %"W_FB_R3_11", double* %".2532"
  %".2534" = getelementptr inbounds double, double* %"R", i64 140
  store double %"W_LAnkSag_12", double* %".2534"
  %".2536" = getelementptr inbounds double, double* %"R", i64 141
  store double %"W_LAnkSag_20", double* %".2536"
  %".2538" = getelementptr inbounds double, double* %"R", i64 142
  store double %"W_FB_R3_21", double* %".2538"
  %".2540" = getelementptr inbounds double, double* %"R", i64 143
  store double %"W_LAnkSag_22", double* %".2540"
  %".2542" = getelementptr inbounds double, double* %"P", i64 48
  store double %"PT_l_leg_ft_x", double* %".2542"
  %".2544" = getelementptr inbounds double, double* %"P", i64 49
  store double %"PT_l_leg_ft_y", double* %".2544"
  %".2546" = getelementptr inbounds double, double* %"P", i64 50
  store double %"PT_l_leg_ft_z", double* %".2546"
  %".2548" = getelementptr inbounds double, double* %"V", i64 48
  store double %"V_0_17", double* %".2548"
  %".2550" = getelementptr inbounds double, double* %"V", i64 49
  store double %"V_1_17", double* %".2550"
  %".2552" = getelementptr inbounds double, double* %"V", i64 50
  store double %"V_2_17", double* %".2552"
  %".2554" = getelementptr inbounds double, double* %"OM", i64 48
  store double %"OM_0_17", double* %".2554"
  %".2556" = getelementptr inbounds double, double* %"OM", i64 49
  store double %"OM_1_17", double* %".2556"
  %".2558" = getelementptr inbounds double, double* %"OM", i64 50
  store double %"OM_2_17", double* %".2558"
  %".2560" = getelementptr inbounds double, double* %"R", i64 144
  store double %"W_LAnkSag_00", double* %".2560"
  %".2562" = getelementptr inbounds double, double* %"R", i64 145
  store double %"W_FB_R3_01", double* %".2562"
  %".2564" = getelementptr inbounds double, double* %"R", i64 146
  store double %"W_LAnkSag_02", double* %".2564"
  %".2566" = getelementptr inbounds double, double* %"R", i64 147
  store double %"W_LAnkSag_10", double* %".2566"
  %".2568" = getelementptr inbounds double, double* %"R", i64 148
  store double %"W_FB_R3_11", double* %".2568"
  %".2570" = getelementptr inbounds double, double* %"R", i64 149
  store double %"W_LAnkSag_12", double* %".2570"
  %".2572" = getelementptr inbounds double, double* %"R", i64 150
  store double %"W_LAnkSag_20", double* %".2572"
  %".2574" = getelementptr inbounds double, double* %"R", i64 151
  store double %"W_FB_R3_21", double* %".2574"
  %".2576" = getelementptr inbounds double, double* %"R", i64 152
  store double %"W_LAnkSag_22", double* %".2576"
  %".2578" = getelementptr inbounds double, double* %"P", i64 51
  store double %"P_LAnkSag_x", double* %".2578"
  %".2580" = getelementptr inbounds double, double* %"P", i64 52
  store double %"P_LAnkSag_y", double* %".2580"
  %".2582" = getelementptr inbounds double, double* %"P", i64 53
  store double %"P_LAnkSag_z", double* %".2582"
  %".2584" = getelementptr inbounds double, double* %"V", i64 51
  store double %"V_0_18", double* %".2584"
  %".2586" = getelementptr inbounds double, double* %"V", i64 52
  store double %"V_1_18", double* %".2586"
  %".2588" = getelementptr inbounds double, double* %"V", i64 53
  store double %"V_2_18", double* %".2588"
  %".2590" = getelementptr inbounds double, double* %"OM", i64 51
  store double %"OM_0_18", double* %".2590"
  %".2592" = getelementptr inbounds double, double* %"OM", i64 52
  store double %"OM_1_18", double* %".2592"
  %".2594" = getelementptr inbounds double, double* %"OM", i64 53
  store double %"OM_2_18", double* %".2594"
  %".2596" = getelementptr inbounds double, double* %"R", i64 153
  store double %"W_LAnkSag_00", double* %".2596"
  %".2598" = getelementptr inbounds double, double* %"R", i64 154
  store double %"W_FB_R3_01", double* %".2598"
  %".2600" = getelementptr inbounds double, double* %"R", i64 155
  store double %"W_LAnkSag_02", double* %".2600"
  %".2602" = getelementptr inbounds double, double* %"R", i64 156
  store double %"W_LAnkSag_10", double* %".2602"
  %".2604" = getelementptr inbounds double, double* %"R", i64 157
  store double %"W_FB_R3_11", double* %".2604"
  %".2606" = getelementptr inbounds double, double* %"R", i64 158
  store double %"W_LAnkSag_12", double* %".2606"
  %".2608" = getelementptr inbounds double, double* %"R", i64 159
  store double %"W_LAnkSag_20", double* %".2608"
  %".2610" = getelementptr inbounds double, double* %"R", i64 160
  store double %"W_FB_R3_21", double* %".2610"
  %".2612" = getelementptr inbounds double, double* %"R", i64 161
  store double %"W_LAnkSag_22", double* %".2612"
  %".2614" = getelementptr inbounds double, double* %"P", i64 54
  store double %"PT_r_hip_x", double* %".2614"
  %".2616" = getelementptr inbounds double, double* %"P", i64 55
  store double %"PT_r_hip_y", double* %".2616"
  %".2618" = getelementptr inbounds double, double* %"P", i64 56
  store double %"PT_r_hip_z", double* %".2618"
  %".2620" = getelementptr inbounds double, double* %"V", i64 54
  store double %"V_0_19", double* %".2620"
  %".2622" = getelementptr inbounds double, double* %"V", i64 55
  store double %"V_1_19", double* %".2622"
  %".2624" = getelementptr inbounds double, double* %"V", i64 56
  store double %"V_2_19", double* %".2624"
  %".2626" = getelementptr inbounds double, double* %"OM", i64 54
  store double %"OM_0_19", double* %".2626"
  %".2628" = getelementptr inbounds double, double* %"OM", i64 55
  store double %"OM_1_19", double* %".2628"
  %".2630" = getelementptr inbounds double, double* %"OM", i64 56
  store double %"OM_2_19", double* %".2630"
  %".2632" = getelementptr inbounds double, double* %"R", i64 162
  store double %"W_RHipSag_00", double* %".2632"
  %".2634" = getelementptr inbounds double, double* %"R", i64 163
  store double %"W_FB_R3_01", double* %".2634"
  %".2636" = getelementptr inbounds double, double* %"R", i64 164
  store double %"W_RHipSag_02", double* %".2636"
  %".2638" = getelementptr inbounds double, double* %"R", i64 165
  store double %"W_RHipSag_10", double* %".2638"
  %".2640" = getelementptr inbounds double, double* %"R", i64 166
  store double %"W_FB_R3_11", double* %".2640"
  %".2642" = getelementptr inbounds double, double* %"R", i64 167
  store double %"W_RHipSag_12", double* %".2642"
  %".2644" = getelementptr inbounds double, double* %"R", i64 168
  store double %"W_RHipSag_20", double* %".2644"
  %".2646" = getelementptr inbounds double, double* %"R", i64 169
  store double %"W_FB_R3_21", double* %".2646"
  %".2648" = getelementptr inbounds double, double* %"R", i64 170
  store double %"W_RHipSag_22", double* %".2648"
  %".2650" = getelementptr inbounds double, double* %"P", i64 57
  store double %"PT_l_hip_x", double* %".2650"
  %".2652" = getelementptr inbounds double, double* %"P", i64 58
  store double %"PT_l_hip_y", double* %".2652"
  %".2654" = getelementptr inbounds double, double* %"P", i64 59
  store double %"PT_l_hip_z", double* %".2654"
  %".2656" = getelementptr inbounds double, double* %"V", i64 57
  store double %"V_0_20", double* %".2656"
  %".2658" = getelementptr inbounds double, double* %"V", i64 58
  store double %"V_1_20", double* %".2658"
  %".2660" = getelementptr inbounds double, double* %"V", i64 59
  store double %"V_2_20", double* %".2660"
  %".2662" = getelementptr inbounds double, double* %"OM", i64 57
  store double %"OM_0_20", double* %".2662"
  %".2664" = getelementptr inbounds double, double* %"OM", i64 58
  store double %"OM_1_20", double* %".2664"
  %".2666" = getelementptr inbounds double, double* %"OM", i64 59
  store double %"OM_2_20", double* %".2666"
  %".2668" = getelementptr inbounds double, double* %"R", i64 171
  store double %"W_LHipSag_00", double* %".2668"
  %".2670" = getelementptr inbounds double, double* %"R", i64 172
  store double %"W_FB_R3_01", double* %".2670"
  %".2672" = getelementptr inbounds double, double* %"R", i64 173
  store double %"W_LHipSag_02", double* %".2672"
  %".2674" = getelementptr inbounds double, double* %"R", i64 174
  store double %"W_LHipSag_10", double* %".2674"
  %".2676" = getelementptr inbounds double, double* %"R", i64 175
  store double %"W_FB_R3_11", double* %".2676"
  %".2678" = getelementptr inbounds double, double* %"R", i64 176
  store double %"W_LHipSag_12", double* %".2678"
  %".2680" = getelementptr inbounds double, double* %"R", i64 177
  store double %"W_LHipSag_20", double* %".2680"
  %".2682" = getelementptr inbounds double, double* %"R", i64 178
  store double %"W_FB_R3_21", double* %".2682"
  %".2684" = getelementptr inbounds double, double* %"R", i64 179
  store double %"W_LHipSag_22", double* %".2684"
  %".2686" = getelementptr inbounds double, double* %"P", i64 60
  store double %"q_FB_T1", double* %".2686"
  %".2688" = getelementptr inbounds double, double* %"P", i64 61
  store double %"q_FB_T2", double* %".2688"
  %".2690" = getelementptr inbounds double, double* %"P", i64 62
  store double %"q_FB_T3", double* %".2690"
  %".2692" = getelementptr inbounds double, double* %"V", i64 60
  store double %"V_0_21", double* %".2692"
  %".2694" = getelementptr inbounds double, double* %"V", i64 61
  store double %"V_1_21", double* %".2694"
  %".2696" = getelementptr inbounds double, double* %"V", i64 62
  store double %"V_2_21", double* %".2696"
  %".2698" = getelementptr inbounds double, double* %"OM", i64 60
  store double %"OM_0_21", double* %".2698"
  %".2700" = getelementptr inbounds double, double* %"OM", i64 61
  store double %"OM_1_21", double* %".2700"
  %".2702" = getelementptr inbounds double, double* %"OM", i64 62
  store double %"OM_2_21", double* %".2702"
  %".2704" = getelementptr inbounds double, double* %"R", i64 180
  store double %"W_FB_R3_00", double* %".2704"
  %".2706" = getelementptr inbounds double, double* %"R", i64 181
  store double %"W_FB_R3_01", double* %".2706"
  %".2708" = getelementptr inbounds double, double* %"R", i64 182
  store double %"S_FB_R2", double* %".2708"
  %".2710" = getelementptr inbounds double, double* %"R", i64 183
  store double %"W_FB_R3_10", double* %".2710"
  %".2712" = getelementptr inbounds double, double* %"R", i64 184
  store double %"W_FB_R3_11", double* %".2712"
  %".2714" = getelementptr inbounds double, double* %"R", i64 185
  store double %"W_FB_R2_12", double* %".2714"
  %".2716" = getelementptr inbounds double, double* %"R", i64 186
  store double %"W_FB_R3_20", double* %".2716"
  %".2718" = getelementptr inbounds double, double* %"R", i64 187
  store double %"W_FB_R3_21", double* %".2718"
  %".2720" = getelementptr inbounds double, double* %"R", i64 188
  store double %"W_FB_R2_22", double* %".2720"
  %".2722" = getelementptr inbounds double, double* %"P", i64 63
  store double %"PT_imu_x", double* %".2722"
  %".2724" = getelementptr inbounds double, double* %"P", i64 64
  store double %"PT_imu_y", double* %".2724"
  %".2726" = getelementptr inbounds double, double* %"P", i64 65
  store double %"PT_imu_z", double* %".2726"
  %".2728" = getelementptr inbounds double, double* %"V", i64 63
  store double %"V_0_22", double* %".2728"
  %".2730" = getelementptr inbounds double, double* %"V", i64 64
  store double %"V_1_22", double* %".2730"
  %".2732" = getelementptr inbounds double, double* %"V", i64 65
  store double %"V_2_22", double* %".2732"
  %".2734" = getelementptr inbounds double, double* %"OM", i64 63
  store double %"OM_0_22", double* %".2734"
  %".2736" = getelementptr inbounds double, double* %"OM", i64 64
  store double %"OM_1_22", double* %".2736"
  %".2738" = getelementptr inbounds double, double* %"OM", i64 65
  store double %"OM_2_22", double* %".2738"
  %".2740" = getelementptr inbounds double, double* %"R", i64 189
  store double %"W_FB_R3_01", double* %".2740"
  %".2742" = getelementptr inbounds double, double* %"R", i64 190
  store double %"S_FB_R2", double* %".2742"
  %".2744" = getelementptr inbounds double, double* %"R", i64 191
  store double %"W_FB_R3_00", double* %".2744"
  %".2746" = getelementptr inbounds double, double* %"R", i64 192
  store double %"W_FB_R3_11", double* %".2746"
  %".2748" = getelementptr inbounds double, double* %"R", i64 193
  store double %"W_FB_R2_12", double* %".2748"
  %".2750" = getelementptr inbounds double, double* %"R", i64 194
  store double %"W_FB_R3_10", double* %".2750"
  %".2752" = getelementptr inbounds double, double* %"R", i64 195
  store double %"W_FB_R3_21", double* %".2752"
  %".2754" = getelementptr inbounds double, double* %"R", i64 196
  store double %"W_FB_R2_22", double* %".2754"
  %".2756" = getelementptr inbounds double, double* %"R", i64 197
  store double %"W_FB_R3_20", double* %".2756"
  %".2758" = getelementptr inbounds double, double* %"P", i64 66
  store double %"PT_trunk_com_x", double* %".2758"
  %".2760" = getelementptr inbounds double, double* %"P", i64 67
  store double %"PT_trunk_com_y", double* %".2760"
  %".2762" = getelementptr inbounds double, double* %"P", i64 68
  store double %"PT_trunk_com_z", double* %".2762"
  %".2764" = getelementptr inbounds double, double* %"V", i64 66
  store double %"V_0_23", double* %".2764"
  %".2766" = getelementptr inbounds double, double* %"V", i64 67
  store double %"V_1_23", double* %".2766"
  %".2768" = getelementptr inbounds double, double* %"V", i64 68
  store double %"V_2_23", double* %".2768"
  %".2770" = getelementptr inbounds double, double* %"OM", i64 66
  store double %"OM_0_23", double* %".2770"
  %".2772" = getelementptr inbounds double, double* %"OM", i64 67
  store double %"OM_1_23", double* %".2772"
  %".2774" = getelementptr inbounds double, double* %"OM", i64 68
  store double %"OM_2_23", double* %".2774"
  %".2776" = getelementptr inbounds double, double* %"R", i64 198
  store double %"W_FB_R3_00", double* %".2776"
  %".2778" = getelementptr inbounds double, double* %"R", i64 199
  store double %"W_FB_R3_01", double* %".2778"
  %".2780" = getelementptr inbounds double, double* %"R", i64 200
  store double %"S_FB_R2", double* %".2780"
  %".2782" = getelementptr inbounds double, double* %"R", i64 201
  store double %"W_FB_R3_10", double* %".2782"
  %".2784" = getelementptr inbounds double, double* %"R", i64 202
  store double %"W_FB_R3_11", double* %".2784"
  %".2786" = getelementptr inbounds double, double* %"R", i64 203
  store double %"W_FB_R2_12", double* %".2786"
  %".2788" = getelementptr inbounds double, double* %"R", i64 204
  store double %"W_FB_R3_20", double* %".2788"
  %".2790" = getelementptr inbounds double, double* %"R", i64 205
  store double %"W_FB_R3_21", double* %".2790"
  %".2792" = getelementptr inbounds double, double* %"R", i64 206
  store double %"W_FB_R2_22", double* %".2792"
  %".2794" = getelementptr inbounds double, double* %"P", i64 69
  store double %"PT_r_neck_x", double* %".2794"
  %".2796" = getelementptr inbounds double, double* %"P", i64 70
  store double %"PT_r_neck_y", double* %".2796"
  %".2798" = getelementptr inbounds double, double* %"P", i64 71
  store double %"PT_r_neck_z", double* %".2798"
  %".2800" = getelementptr inbounds double, double* %"V", i64 69
  store double %"V_0_24", double* %".2800"
  %".2802" = getelementptr inbounds double, double* %"V", i64 70
  store double %"V_1_24", double* %".2802"
  %".2804" = getelementptr inbounds double, double* %"V", i64 71
  store double %"V_2_24", double* %".2804"
  %".2806" = getelementptr inbounds double, double* %"OM", i64 69
  store double %"OM_0_24", double* %".2806"
  %".2808" = getelementptr inbounds double, double* %"OM", i64 70
  store double %"OM_1_24", double* %".2808"
  %".2810" = getelementptr inbounds double, double* %"OM", i64 71
  store double %"OM_2_24", double* %".2810"
  %".2812" = getelementptr inbounds double, double* %"R", i64 207
  store double %"W_FB_R3_00", double* %".2812"
  %".2814" = getelementptr inbounds double, double* %"R", i64 208
  store double %"W_FB_R3_01", double* %".2814"
  %".2816" = getelementptr inbounds double, double* %"R", i64 209
  store double %"S_FB_R2", double* %".2816"
  %".2818" = getelementptr inbounds double, double* %"R", i64 210
  store double %"W_FB_R3_10", double* %".2818"
  %".2820" = getelementptr inbounds double, double* %"R", i64 211
  store double %"W_FB_R3_11", double* %".2820"
  %".2822" = getelementptr inbounds double, double* %"R", i64 212
  store double %"W_FB_R2_12", double* %".2822"
  %".2824" = getelementptr inbounds double, double* %"R", i64 213
  store double %"W_FB_R3_20", double* %".2824"
  %".2826" = getelementptr inbounds double, double* %"R", i64 214
  store double %"W_FB_R3_21", double* %".2826"
  %".2828" = getelementptr inbounds double, double* %"R", i64 215
  store double %"W_FB_R2_22", double* %".2828"
  %".2830" = getelementptr inbounds double, double* %"P", i64 72
  store double %"PT_l_neck_x", double* %".2830"
  %".2832" = getelementptr inbounds double, double* %"P", i64 73
  store double %"PT_l_neck_y", double* %".2832"
  %".2834" = getelementptr inbounds double, double* %"P", i64 74
  store double %"PT_l_neck_z", double* %".2834"
  %".2836" = getelementptr inbounds double, double* %"V", i64 72
  store double %"V_0_25", double* %".2836"
  %".2838" = getelementptr inbounds double, double* %"V", i64 73
  store double %"V_1_25", double* %".2838"
  %".2840" = getelementptr inbounds double, double* %"V", i64 74
  store double %"V_2_25", double* %".2840"
  %".2842" = getelementptr inbounds double, double* %"OM", i64 72
  store double %"OM_0_25", double* %".2842"
  %".2844" = getelementptr inbounds double, double* %"OM", i64 73
  store double %"OM_1_25", double* %".2844"
  %".2846" = getelementptr inbounds double, double* %"OM", i64 74
  store double %"OM_2_25", double* %".2846"
  %".2848" = getelementptr inbounds double, double* %"R", i64 216
  store double %"W_FB_R3_00", double* %".2848"
  %".2850" = getelementptr inbounds double, double* %"R", i64 217
  store double %"W_FB_R3_01", double* %".2850"
  %".2852" = getelementptr inbounds double, double* %"R", i64 218
  store double %"S_FB_R2", double* %".2852"
  %".2854" = getelementptr inbounds double, double* %"R", i64 219
  store double %"W_FB_R3_10", double* %".2854"
  %".2856" = getelementptr inbounds double, double* %"R", i64 220
  store double %"W_FB_R3_11", double* %".2856"
  %".2858" = getelementptr inbounds double, double* %"R", i64 221
  store double %"W_FB_R2_12", double* %".2858"
  %".2860" = getelementptr inbounds double, double* %"R", i64 222
  store double %"W_FB_R3_20", double* %".2860"
  %".2862" = getelementptr inbounds double, double* %"R", i64 223
  store double %"W_FB_R3_21", double* %".2862"
  %".2864" = getelementptr inbounds double, double* %"R", i64 224
  store double %"W_FB_R2_22", double* %".2864"
  %".2866" = getelementptr inbounds double, double* %"P", i64 75
  store double %"dpt_r_rope_fixed_x", double* %".2866"
  %".2868" = getelementptr inbounds double, double* %"P", i64 76
  store double %"dpt_r_rope_fixed_y", double* %".2868"
  %".2870" = getelementptr inbounds double, double* %"P", i64 77
  store double %"dpt_r_rope_fixed_z", double* %".2870"
  %".2872" = getelementptr inbounds double, double* %"V", i64 75
  store double              0x0, double* %".2872"
  %".2874" = getelementptr inbounds double, double* %"V", i64 76
  store double              0x0, double* %".2874"
  %".2876" = getelementptr inbounds double, double* %"V", i64 77
  store double              0x0, double* %".2876"
  %".2878" = getelementptr inbounds double, double* %"OM", i64 75
  store double              0x0, double* %".2878"
  %".2880" = getelementptr inbounds double, double* %"OM", i64 76
  store double              0x0, double* %".2880"
  %".2882" = getelementptr inbounds double, double* %"OM", i64 77
  store double              0x0, double* %".2882"
  %".2884" = getelementptr inbounds double, double* %"R", i64 225
  store double 0x3ff0000000000000, double* %".2884"
  %".2886" = getelementptr inbounds double, double* %"R", i64 226
  store double              0x0, double* %".2886"
  %".2888" = getelementptr inbounds double, double* %"R", i64 227
  store double              0x0, double* %".2888"
  %".2890" = getelementptr inbounds double, double* %"R", i64 228
  store double              0x0, double* %".2890"
  %".2892" = getelementptr inbounds double, double* %"R", i64 229
  store double 0x3ff0000000000000, double* %".2892"
  %".2894" = getelementptr inbounds double, double* %"R", i64 230
  store double              0x0, double* %".2894"
  %".2896" = getelementptr inbounds double, double* %"R", i64 231
  store double              0x0, double* %".2896"
  %".2898" = getelementptr inbounds double, double* %"R", i64 232
  store double              0x0, double* %".2898"
  %".2900" = getelementptr inbounds double, double* %"R", i64 233
  store double 0x3ff0000000000000, double* %".2900"
  %".2902" = getelementptr inbounds double, double* %"P", i64 78
  store double %"dpt_l_rope_fixed_x", double* %".2902"
  %".2904" = getelementptr inbounds double, double* %"P", i64 79
  store double %"dpt_l_rope_fixed_y", double* %".2904"
  %".2906" = getelementptr inbounds double, double* %"P", i64 80
  store double %"dpt_l_rope_fixed_z", double* %".2906"
  %".2908" = getelementptr inbounds double, double* %"V", i64 78
  store double              0x0, double* %".2908"
  %".2910" = getelementptr inbounds double, double* %"V", i64 79
  store double              0x0, double* %".2910"
  %".2912" = getelementptr inbounds double, double* %"V", i64 80
  store double              0x0, double* %".2912"
  %".2914" = getelementptr inbounds double, double* %"OM", i64 78
  store double              0x0, double* %".2914"
  %".2916" = getelementptr inbounds double, double* %"OM", i64 79
  store double              0x0, double* %".2916"
  %".2918" = getelementptr inbounds double, double* %"OM", i64 80
  store double              0x0, double* %".2918"
  %".2920" = getelementptr inbounds double, double* %"R", i64 234
  store double 0x3ff0000000000000, double* %".2920"
  %".2922" = getelementptr inbounds double, double* %"R", i64 235
  store double              0x0, double* %".2922"
  %".2924" = getelementptr inbounds double, double* %"R", i64 236
  store double              0x0, double* %".2924"
  %".2926" = getelementptr inbounds double, double* %"R", i64 237
  store double              0x0, double* %".2926"
  %".2928" = getelementptr inbounds double, double* %"R", i64 238
  store double 0x3ff0000000000000, double* %".2928"
  %".2930" = getelementptr inbounds double, double* %"R", i64 239
  store double              0x0, double* %".2930"
  %".2932" = getelementptr inbounds double, double* %"R", i64 240
  store double              0x0, double* %".2932"
  %".2934" = getelementptr inbounds double, double* %"R", i64 241
  store double              0x0, double* %".2934"
  %".2936" = getelementptr inbounds double, double* %"R", i64 242
  store double 0x3ff0000000000000, double* %".2936"
  ret void
}

declare double @"llvm.cos.f64"(double %".1")

declare double @"llvm.sin.f64"(double %".1")
