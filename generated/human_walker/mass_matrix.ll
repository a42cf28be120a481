; ModuleID = "mbs_human_walker_mass_matrix_c6e2f3e42ecd638a"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_mass_matrix_c6e2f3e42ecd638a"(double* noalias %"q", double* noalias %"trig", double* noalias %"params", double* noalias %"M") noinline nounwind
{
entry:
  %".6" = getelementptr inbounds double, double* %"params", i64 81
  %"m_l_foot" = load double, double* %".6"
  %".8" = getelementptr inbounds double, double* %"params", i64 68
  %"m_l_shank" = load double, double* %".8"
  %"MC_LKneeSag" = fadd double %"m_l_foot", %"m_l_shank"
  %".11" = getelementptr inbounds double, double* %"params", i64 55
  %"m_l_thigh" = load double, double* %".11"
  %"MC_LHipSag" = fadd double %"MC_LKneeSag", %"m_l_thigh"
  %".14" = getelementptr inbounds double, double* %"params", i64 42
  %"m_r_foot" = load double, double* %".14"
  %".16" = getelementptr inbounds double, double* %"params", i64 29
  %"m_r_shank" = load double, double* %".16"
  %"MC_RKneeSag" = fadd double %"m_r_foot", %"m_r_shank"
  %".19" = getelementptr inbounds double, double* %"params", i64 16
  %"m_r_thigh" = load double, double* %".19"
  %"MC_RHipSag" = fadd double %"MC_RKneeSag", %"m_r_thigh"
  %".22" = fadd double %"MC_LHipSag", %"MC_RHipSag"
  %".23" = getelementptr inbounds double, double* %"params", i64 3
  %"m_HAT" = load double, double* %".23"
  %"MC_FB_R2" = fadd double %".22", %"m_HAT"
  %".26" = getelementptr inbounds double, double* %"params", i64 88
  %"In_l_foot_yy" = load double, double* %".26"
  %".28" = getelementptr inbounds double, double* %"params", i64 82
  %"l_l_foot_x" = load double, double* %".28"
  %".30" = fmul double %"m_l_foot", %"l_l_foot_x"
  %".31" = fmul double %".30", %"l_l_foot_x"
  %"JC_LAnkSag_11" = fadd double %"In_l_foot_yy", %".31"
  %"HC_LAnkSag_x" = fmul double %"l_l_foot_x", %"m_l_foot"
  %".34" = fsub double 0x8000000000000000, %"HC_LAnkSag_x"
  %".35" = getelementptr inbounds double, double* %"trig", i64 8
  %"S_LAnkSag" = load double, double* %".35"
  %"RH_LAnkSag_z" = fmul double %".34", %"S_LAnkSag"
  %".38" = getelementptr inbounds double, double* %"params", i64 75
  %"In_l_shank_yy" = load double, double* %".38"
  %".40" = fadd double %"In_l_shank_yy", %"JC_LAnkSag_11"
  %".41" = getelementptr inbounds double, double* %"params", i64 80
  %"d_l_foot_z" = load double, double* %".41"
  %".43" = fmul double %"m_l_foot", %"d_l_foot_z"
  %".44" = fmul double %".43", %"d_l_foot_z"
  %".45" = fadd double %".40", %".44"
  %".46" = getelementptr inbounds double, double* %"params", i64 71
  %"l_l_shank_z" = load double, double* %".46"
  %".48" = fmul double %"m_l_shank", %"l_l_shank_z"
  %".49" = fmul double %".48", %"l_l_shank_z"
  %".50" = fadd double %".45", %".49"
  %".51" = fmul double 0x4000000000000000, %"RH_LAnkSag_z"
  %".52" = fmul double %".51", %"d_l_foot_z"
  %"JC_LKneeSag_11" = fadd double %".50", %".52"
  %".54" = getelementptr inbounds double, double* %"trig", i64 17
  %"C_LAnkSag" = load double, double* %".54"
  %"RH_LAnkSag_x" = fmul double %"C_LAnkSag", %"HC_LAnkSag_x"
  %".57" = fmul double %"d_l_foot_z", %"m_l_foot"
  %".58" = fadd double %"RH_LAnkSag_z", %".57"
  %".59" = fmul double %"l_l_shank_z", %"m_l_shank"
  %"HC_LKneeSag_z" = fadd double %".58", %".59"
  %".61" = getelementptr inbounds double, double* %"trig", i64 16
  %"C_LKneeSag" = load double, double* %".61"
  %".63" = fmul double %"C_LKneeSag", %"HC_LKneeSag_z"
  %".64" = getelementptr inbounds double, double* %"trig", i64 7
  %"S_LKneeSag" = load double, double* %".64"
  %".66" = fmul double %"RH_LAnkSag_x", %"S_LKneeSag"
  %"RH_LKneeSag_z" = fsub double %".63", %".66"
  %".68" = getelementptr inbounds double, double* %"params", i64 62
  %"In_l_thigh_yy" = load double, double* %".68"
  %".70" = fadd double %"In_l_thigh_yy", %"JC_LKneeSag_11"
  %".71" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".71"
  %".73" = fmul double %"MC_LKneeSag", %"d_l_shank_z"
  %".74" = fmul double %".73", %"d_l_shank_z"
  %".75" = fadd double %".70", %".74"
  %".76" = getelementptr inbounds double, double* %"params", i64 58
  %"l_l_thigh_z" = load double, double* %".76"
  %".78" = fmul double %"m_l_thigh", %"l_l_thigh_z"
  %".79" = fmul double %".78", %"l_l_thigh_z"
  %".80" = fadd double %".75", %".79"
  %".81" = fmul double 0x4000000000000000, %"RH_LKneeSag_z"
  %".82" = fmul double %".81", %"d_l_shank_z"
  %"JC_LHipSag_11" = fadd double %".80", %".82"
  %".84" = getelementptr inbounds double, double* %"params", i64 49
  %"In_r_foot_yy" = load double, double* %".84"
  %".86" = getelementptr inbounds double, double* %"params", i64 43
  %"l_r_foot_x" = load double, double* %".86"
  %".88" = fmul double %"m_r_foot", %"l_r_foot_x"
  %".89" = fmul double %".88", %"l_r_foot_x"
  %"JC_RAnkSag_11" = fadd double %"In_r_foot_yy", %".89"
  %"HC_RAnkSag_x" = fmul double %"l_r_foot_x", %"m_r_foot"
  %".92" = fsub double 0x8000000000000000, %"HC_RAnkSag_x"
  %".93" = getelementptr inbounds double, double* %"trig", i64 5
  %"S_RAnkSag" = load double, double* %".93"
  %"RH_RAnkSag_z" = fmul double %".92", %"S_RAnkSag"
  %".96" = getelementptr inbounds double, double* %"params", i64 36
  %"In_r_shank_yy" = load double, double* %".96"
  %".98" = fadd double %"In_r_shank_yy", %"JC_RAnkSag_11"
  %".99" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".99"
  %".101" = fmul double %"m_r_foot", %"d_r_foot_z"
  %".102" = fmul double %".101", %"d_r_foot_z"
  %".103" = fadd double %".98", %".102"
  %".104" = getelementptr inbounds double, double* %"params", i64 32
  %"l_r_shank_z" = load double, double* %".104"
  %".106" = fmul double %"m_r_shank", %"l_r_shank_z"
  %".107" = fmul double %".106", %"l_r_shank_z"
  %".108" = fadd double %".103", %".107"
  %".109" = fmul double 0x4000000000000000, %"RH_RAnkSag_z"
  %".110" = fmul double %".109", %"d_r_foot_z"
  %"JC_RKneeSag_11" = fadd double %".108", %".110"
  %".112" = getelementptr inbounds double, double* %"trig", i64 14
  %"C_RAnkSag" = load double, double* %".112"
  %"RH_RAnkSag_x" = fmul double %"C_RAnkSag", %"HC_RAnkSag_x"
  %".115" = fmul double %"d_r_foot_z", %"m_r_foot"
  %".116" = fadd double %"RH_RAnkSag_z", %".115"
  %".117" = fmul double %"l_r_shank_z", %"m_r_shank"
  %"HC_RKneeSag_z" = fadd double %".116", %".117"
  %".119" = getelementptr inbounds double, double* %"trig", i64 13
  %"C_RKneeSag" = load double, double* %".119"
  %".121" = fmul double %"C_RKneeSag", %"HC_RKneeSag_z"
  %".122" = getelementptr inbounds double, double* %"trig", i64 4
  %"S_RKneeSag" = load double, double* %".122"
  %".124" = fmul double %"RH_RAnkSag_x", %"S_RKneeSag"
  %"RH_RKneeSag_z" = fsub double %".121", %".124"
  %".126" = getelementptr inbounds double, double* %"params", i64 23
  %"In_r_thigh_yy" = load double, double* %".126"
  %".128" = fadd double %"In_r_thigh_yy", %"JC_RKneeSag_11"
  %".129" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".129"
  %".131" = fmul double %"MC_RKneeSag", %"d_r_shank_z"
  %".132" = fmul double %".131", %"d_r_shank_z"
  %".133" = fadd double %".128", %".132"
  %".134" = getelementptr inbounds double, double* %"params", i64 19
  %"l_r_thigh_z" = load double, double* %".134"
  %".136" = fmul double %"m_r_thigh", %"l_r_thigh_z"
  %".137" = fmul double %".136", %"l_r_thigh_z"
  %".138" = fadd double %".133", %".137"
  %".139" = fmul double 0x4000000000000000, %"RH_RKneeSag_z"
  %".140" = fmul double %".139", %"d_r_shank_z"
  %"JC_RHipSag_11" = fadd double %".138", %".140"
  %".142" = getelementptr inbounds double, double* %"params", i64 10
  %"In_HAT_yy" = load double, double* %".142"
  %".144" = fadd double %"In_HAT_yy", %"JC_LHipSag_11"
  %".145" = fadd double %".144", %"JC_RHipSag_11"
  %".146" = getelementptr inbounds double, double* %"params", i64 6
  %"l_HAT_z" = load double, double* %".146"
  %".148" = fmul double %"m_HAT", %"l_HAT_z"
  %".149" = fmul double %".148", %"l_HAT_z"
  %"JC_FB_R2_11" = fadd double %".145", %".149"
  %".151" = fmul double %"C_RKneeSag", %"RH_RAnkSag_x"
  %".152" = fmul double %"HC_RKneeSag_z", %"S_RKneeSag"
  %"RH_RKneeSag_x" = fadd double %".151", %".152"
  %".154" = fmul double %"MC_RKneeSag", %"d_r_shank_z"
  %".155" = fadd double %"RH_RKneeSag_z", %".154"
  %".156" = fmul double %"l_r_thigh_z", %"m_r_thigh"
  %"HC_RHipSag_z" = fadd double %".155", %".156"
  %".158" = getelementptr inbounds double, double* %"trig", i64 12
  %"C_RHipSag" = load double, double* %".158"
  %".160" = fmul double %"C_RHipSag", %"RH_RKneeSag_x"
  %".161" = getelementptr inbounds double, double* %"trig", i64 3
  %"S_RHipSag" = load double, double* %".161"
  %".163" = fmul double %"HC_RHipSag_z", %"S_RHipSag"
  %"RH_RHipSag_x" = fadd double %".160", %".163"
  %".165" = fmul double %"C_LKneeSag", %"RH_LAnkSag_x"
  %".166" = fmul double %"HC_LKneeSag_z", %"S_LKneeSag"
  %"RH_LKneeSag_x" = fadd double %".165", %".166"
  %".168" = fmul double %"MC_LKneeSag", %"d_l_shank_z"
  %".169" = fadd double %"RH_LKneeSag_z", %".168"
  %".170" = fmul double %"l_l_thigh_z", %"m_l_thigh"
  %"HC_LHipSag_z" = fadd double %".169", %".170"
  %".172" = getelementptr inbounds double, double* %"trig", i64 15
  %"C_LHipSag" = load double, double* %".172"
  %".174" = fmul double %"C_LHipSag", %"RH_LKneeSag_x"
  %".175" = getelementptr inbounds double, double* %"trig", i64 6
  %"S_LHipSag" = load double, double* %".175"
  %".177" = fmul double %"HC_LHipSag_z", %"S_LHipSag"
  %"RH_LHipSag_x" = fadd double %".174", %".177"
  %"HC_FB_R2_x" = fadd double %"RH_LHipSag_x", %"RH_RHipSag_x"
  %".180" = fmul double %"C_RHipSag", %"HC_RHipSag_z"
  %".181" = fmul double %"RH_RKneeSag_x", %"S_RHipSag"
  %"RH_RHipSag_z" = fsub double %".180", %".181"
  %".183" = fmul double %"C_LHipSag", %"HC_LHipSag_z"
  %".184" = fmul double %"RH_LKneeSag_x", %"S_LHipSag"
  %"RH_LHipSag_z" = fsub double %".183", %".184"
  %".186" = fadd double %"RH_LHipSag_z", %"RH_RHipSag_z"
  %".187" = fmul double %"l_HAT_z", %"m_HAT"
  %"HC_FB_R2_z" = fadd double %".186", %".187"
  %".189" = getelementptr inbounds double, double* %"trig", i64 11
  %"C_FB_R2" = load double, double* %".189"
  %".191" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".192" = fmul double %".191", %"HC_FB_R2_x"
  %".193" = getelementptr inbounds double, double* %"trig", i64 2
  %"S_FB_R2" = load double, double* %".193"
  %".195" = fmul double %"HC_FB_R2_z", %"S_FB_R2"
  %"PF_FB_R2_FB_R2_z" = fsub double %".192", %".195"
  %".197" = fmul double %"C_FB_R2", %"HC_FB_R2_z"
  %".198" = fmul double %"HC_FB_R2_x", %"S_FB_R2"
  %"PF_FB_R2_FB_R2_x" = fsub double %".197", %".198"
  %".200" = fmul double %"C_RHipSag", %"HC_RHipSag_z"
  %".201" = fmul double %"RH_RKneeSag_x", %"S_RHipSag"
  %"PF_RHipSag_RHipSag_x" = fsub double %".200", %".201"
  %".203" = fsub double 0x8000000000000000, %"C_RHipSag"
  %".204" = fmul double %".203", %"RH_RKneeSag_x"
  %".205" = fmul double %"HC_RHipSag_z", %"S_RHipSag"
  %"PF_RHipSag_RHipSag_z" = fsub double %".204", %".205"
  %".207" = fmul double %"C_FB_R2", %"PF_RHipSag_RHipSag_z"
  %".208" = fmul double %"PF_RHipSag_RHipSag_x", %"S_FB_R2"
  %"PF_RHipSag_FB_R2_z" = fsub double %".207", %".208"
  %".210" = fmul double %"C_FB_R2", %"PF_RHipSag_RHipSag_x"
  %".211" = fmul double %"PF_RHipSag_RHipSag_z", %"S_FB_R2"
  %"PF_RHipSag_FB_R2_x" = fadd double %".210", %".211"
  %".213" = fmul double %"C_RKneeSag", %"HC_RKneeSag_z"
  %".214" = fmul double %"RH_RAnkSag_x", %"S_RKneeSag"
  %"PF_RKneeSag_RKneeSag_x" = fsub double %".213", %".214"
  %".216" = fmul double %"PF_RKneeSag_RKneeSag_x", %"d_r_shank_z"
  %"LF_RKneeSag_RKneeSag_y" = fadd double %"JC_RKneeSag_11", %".216"
  %".218" = fsub double 0x8000000000000000, %"C_RKneeSag"
  %".219" = fmul double %".218", %"RH_RAnkSag_x"
  %".220" = fmul double %"HC_RKneeSag_z", %"S_RKneeSag"
  %"PF_RKneeSag_RKneeSag_z" = fsub double %".219", %".220"
  %".222" = fmul double %"C_RHipSag", %"PF_RKneeSag_RKneeSag_x"
  %".223" = fmul double %"PF_RKneeSag_RKneeSag_z", %"S_RHipSag"
  %"PF_RKneeSag_RHipSag_x" = fadd double %".222", %".223"
  %".225" = fmul double %"C_RHipSag", %"PF_RKneeSag_RKneeSag_z"
  %".226" = fmul double %"PF_RKneeSag_RKneeSag_x", %"S_RHipSag"
  %"PF_RKneeSag_RHipSag_z" = fsub double %".225", %".226"
  %".228" = fmul double %"C_FB_R2", %"PF_RKneeSag_RHipSag_z"
  %".229" = fmul double %"PF_RKneeSag_RHipSag_x", %"S_FB_R2"
  %"PF_RKneeSag_FB_R2_z" = fsub double %".228", %".229"
  %".231" = fmul double %"C_FB_R2", %"PF_RKneeSag_RHipSag_x"
  %".232" = fmul double %"PF_RKneeSag_RHipSag_z", %"S_FB_R2"
  %"PF_RKneeSag_FB_R2_x" = fadd double %".231", %".232"
  %".234" = fsub double 0x8000000000000000, %"HC_RAnkSag_x"
  %"PF_RAnkSag_RAnkSag_x" = fmul double %".234", %"S_RAnkSag"
  %".236" = fmul double %"PF_RAnkSag_RAnkSag_x", %"d_r_foot_z"
  %"LF_RAnkSag_RAnkSag_y" = fadd double %"JC_RAnkSag_11", %".236"
  %".238" = fsub double 0x8000000000000000, %"C_RAnkSag"
  %"PF_RAnkSag_RAnkSag_z" = fmul double %".238", %"HC_RAnkSag_x"
  %".240" = fmul double %"C_RKneeSag", %"PF_RAnkSag_RAnkSag_x"
  %".241" = fmul double %"PF_RAnkSag_RAnkSag_z", %"S_RKneeSag"
  %"PF_RAnkSag_RKneeSag_x" = fadd double %".240", %".241"
  %".243" = fmul double %"PF_RAnkSag_RKneeSag_x", %"d_r_shank_z"
  %"LF_RAnkSag_RKneeSag_y" = fadd double %"LF_RAnkSag_RAnkSag_y", %".243"
  %".245" = fmul double %"C_RKneeSag", %"PF_RAnkSag_RAnkSag_z"
  %".246" = fmul double %"PF_RAnkSag_RAnkSag_x", %"S_RKneeSag"
  %"PF_RAnkSag_RKneeSag_z" = fsub double %".245", %".246"
  %".248" = fmul double %"C_RHipSag", %"PF_RAnkSag_RKneeSag_x"
  %".249" = fmul double %"PF_RAnkSag_RKneeSag_z", %"S_RHipSag"
  %"PF_RAnkSag_RHipSag_x" = fadd double %".248", %".249"
  %".251" = fmul double %"C_RHipSag", %"PF_RAnkSag_RKneeSag_z"
  %".252" = fmul double %"PF_RAnkSag_RKneeSag_x", %"S_RHipSag"
  %"PF_RAnkSag_RHipSag_z" = fsub double %".251", %".252"
  %".254" = fmul double %"C_FB_R2", %"PF_RAnkSag_RHipSag_z"
  %".255" = fmul double %"PF_RAnkSag_RHipSag_x", %"S_FB_R2"
  %"PF_RAnkSag_FB_R2_z" = fsub double %".254", %".255"
  %".257" = fmul double %"C_FB_R2", %"PF_RAnkSag_RHipSag_x"
  %".258" = fmul double %"PF_RAnkSag_RHipSag_z", %"S_FB_R2"
  %"PF_RAnkSag_FB_R2_x" = fadd double %".257", %".258"
  %".260" = fmul double %"C_LHipSag", %"HC_LHipSag_z"
  %".261" = fmul double %"RH_LKneeSag_x", %"S_LHipSag"
  %"PF_LHipSag_LHipSag_x" = fsub double %".260", %".261"
  %".263" = fsub double 0x8000000000000000, %"C_LHipSag"
  %".264" = fmul double %".263", %"RH_LKneeSag_x"
  %".265" = fmul double %"HC_LHipSag_z", %"S_LHipSag"
  %"PF_LHipSag_LHipSag_z" = fsub double %".264", %".265"
  %".267" = fmul double %"C_FB_R2", %"PF_LHipSag_LHipSag_z"
  %".268" = fmul double %"PF_LHipSag_LHipSag_x", %"S_FB_R2"
  %"PF_LHipSag_FB_R2_z" = fsub double %".267", %".268"
  %".270" = fmul double %"C_FB_R2", %"PF_LHipSag_LHipSag_x"
  %".271" = fmul double %"PF_LHipSag_LHipSag_z", %"S_FB_R2"
  %"PF_LHipSag_FB_R2_x" = fadd double %".270", %".271"
  %".273" = fmul double %"C_LKneeSag", %"HC_LKneeSag_z"
  %".274" = fmul double %"RH_LAnkSag_x", %"S_LKneeSag"
  %"PF_LKneeSag_LKneeSag_x" = fsub double %".273", %".274"
  %".276" = fmul double %"PF_LKneeSag_LKneeSag_x", %"d_l_shank_z"
  %"LF_LKneeSag_LKneeSag_y" = fadd double %"JC_LKneeSag_11", %".276"
  %".278" = fsub double 0x8000000000000000, %"C_LKneeSag"
  %".279" = fmul double %".278", %"RH_LAnkSag_x"
  %".280" = fmul double %"HC_LKneeSag_z", %"S_LKneeSag"
  %"PF_LKneeSag_LKneeSag_z" = fsub double %".279", %".280"
  %".282" = fmul double %"C_LHipSag", %"PF_LKneeSag_LKneeSag_x"
  %".283" = fmul double %"PF_LKneeSag_LKneeSag_z", %"S_LHipSag"
  %"PF_LKneeSag_LHipSag_x" = fadd double %".282", %".283"
  %".285" = fmul double %"C_LHipSag", %"PF_LKneeSag_LKneeSag_z"
  %".286" = fmul double %"PF_LKneeSag_LKneeSag_x", %"S_LHipSag"
  %"PF_LKneeSag_LHipSag_z" = fsub double %".285", %".286"
  %".288" = fmul double %"C_FB_R2", %"PF_LKneeSag_LHipSag_z"
  %".289" = fmul double %"PF_LKneeSag_LHipSag_x", %"S_FB_R2"
  %"PF_LKneeSag_FB_R2_z" = fsub double %".288", %".289"
  %".291" = fmul double %"C_FB_R2", %"PF_LKneeSag_LHipSag_x"
  %".292" = fmul double %"PF_LKneeSag_LHipSag_z", %"S_FB_R2"
  %"PF_LKneeSag_FB_R2_x" = fadd double %".291", %".292"
  %".294" = fsub double 0x8000000000000000, %"HC_LAnkSag_x"
  %"PF_LAnkSag_LAnkSag_x" = fmul double %".294", %"S_LAnkSag"
  %".296" = fmul double %"PF_LAnkSag_LAnkSag_x", %"d_l_foot_z"
  %"LF_LAnkSag_LAnkSag_y" = fadd double %"JC_LAnkSag_11", %".296"
  %".298" = fsub double 0x8000000000000000, %"C_LAnkSag"
  %"PF_LAnkSag_LAnkSag_z" = fmul double %".298", %"HC_LAnkSag_x"
  %".300" = fmul double %"C_LKneeSag", %"PF_LAnkSag_LAnkSag_x"
  %".301" = fmul double %"PF_LAnkSag_LAnkSag_z", %"S_LKneeSag"
  %"PF_LAnkSag_LKneeSag_x" = fadd double %".300", %".301"
  %".303" = fmul double %"PF_LAnkSag_LKneeSag_x", %"d_l_shank_z"
  %"LF_LAnkSag_LKneeSag_y" = fadd double %"LF_LAnkSag_LAnkSag_y", %".303"
  %".305" = fmul double %"C_LKneeSag", %"PF_LAnkSag_LAnkSag_z"
  %".306" = fmul double %"PF_LAnkSag_LAnkSag_x", %"S_LKneeSag"
  %"PF_LAnkSag_LKneeSag_z" = fsub double %".305", %".306"
  %".308" = fmul double %"C_LHipSag", %"PF_LAnkSag_LKneeSag_x"
  %".309" = fmul double %"PF_LAnkSag_LKneeSag_z", %"S_LHipSag"
  %"PF_LAnkSag_LHipSag_x" = fadd double %".308", %".309"
  %".311" = fmul double %"C_LHipSag", %"PF_LAnkSag_LKneeSag_z"
  %".312" = fmul double %"PF_LAnkSag_LKneeSag_x", %"S_LHipSag"
  %"PF_LAnkSag_LHipSag_z" = fsub double %".311", %".312"
  %".314" = fmul double %"C_FB_R2", %"PF_LAnkSag_LHipSag_z"
  %".315" = fmul double %"PF_LAnkSag_LHipSag_x", %"S_FB_R2"
  %"PF_LAnkSag_FB_R2_z" = fsub double %".314", %".315"
  %".317" = fmul double %"C_FB_R2", %"PF_LAnkSag_LHipSag_x"
  %".318" = fmul double %"PF_LAnkSag_LHipSag_z", %"S_FB_R2"
  %"PF_LAnkSag_FB_R2_x" = fadd double %".317", %".318"
  %".320" = getelementptr inbounds double, double* %"M", i64 0
  store double %"MC_FB_R2", double* %".320"
  %".322" = getelementptr inbounds double, double* %"M", i64 10
  store double %"MC_FB_R2", double* %".322"
  %".324" = getelementptr inbounds double, double* %"M", i64 20
  store double %"JC_FB_R2_11", double* %".324"
  %".326" = getelementptr inbounds double, double* %"M", i64 19
  store double %"PF_FB_R2_FB_R2_z", double* %".326"
  %".328" = getelementptr inbounds double, double* %"M", i64 18
  store double %"PF_FB_R2_FB_R2_x", double* %".328"
  %".330" = getelementptr inbounds double, double* %"M", i64 30
  store double %"JC_RHipSag_11", double* %".330"
  %".332" = getelementptr inbounds double, double* %"M", i64 29
  store double %"JC_RHipSag_11", double* %".332"
  %".334" = getelementptr inbounds double, double* %"M", i64 28
  store double %"PF_RHipSag_FB_R2_z", double* %".334"
  %".336" = getelementptr inbounds double, double* %"M", i64 27
  store double %"PF_RHipSag_FB_R2_x", double* %".336"
  %".338" = getelementptr inbounds double, double* %"M", i64 40
  store double %"JC_RKneeSag_11", double* %".338"
  %".340" = getelementptr inbounds double, double* %"M", i64 39
  store double %"LF_RKneeSag_RKneeSag_y", double* %".340"
  %".342" = getelementptr inbounds double, double* %"M", i64 38
  store double %"LF_RKneeSag_RKneeSag_y", double* %".342"
  %".344" = getelementptr inbounds double, double* %"M", i64 37
  store double %"PF_RKneeSag_FB_R2_z", double* %".344"
  %".346" = getelementptr inbounds double, double* %"M", i64 36
  store double %"PF_RKneeSag_FB_R2_x", double* %".346"
  %".348" = getelementptr inbounds double, double* %"M", i64 50
  store double %"JC_RAnkSag_11", double* %".348"
  %".350" = getelementptr inbounds double, double* %"M", i64 49
  store double %"LF_RAnkSag_RAnkSag_y", double* %".350"
  %".352" = getelementptr inbounds double, double* %"M", i64 48
  store double %"LF_RAnkSag_RKneeSag_y", double* %".352"
  %".354" = getelementptr inbounds double, double* %"M", i64 47
  store double %"LF_RAnkSag_RKneeSag_y", double* %".354"
  %".356" = getelementptr inbounds double, double* %"M", i64 46
  store double %"PF_RAnkSag_FB_R2_z", double* %".356"
  %".358" = getelementptr inbounds double, double* %"M", i64 45
  store double %"PF_RAnkSag_FB_R2_x", double* %".358"
  %".360" = getelementptr inbounds double, double* %"M", i64 60
  store double %"JC_LHipSag_11", double* %".360"
  %".362" = getelementptr inbounds double, double* %"M", i64 56
  store double %"JC_LHipSag_11", double* %".362"
  %".364" = getelementptr inbounds double, double* %"M", i64 55
  store double %"PF_LHipSag_FB_R2_z", double* %".364"
  %".366" = getelementptr inbounds double, double* %"M", i64 54
  store double %"PF_LHipSag_FB_R2_x", double* %".366"
  %".368" = getelementptr inbounds double, double* %"M", i64 70
  store double %"JC_LKneeSag_11", double* %".368"
  %".370" = getelementptr inbounds double, double* %"M", i64 69
  store double %"LF_LKneeSag_LKneeSag_y", double* %".370"
  %".372" = getelementptr inbounds double, double* %"M", i64 65
  store double %"LF_LKneeSag_LKneeSag_y", double* %".372"
  %".374" = getelementptr inbounds double, double* %"M", i64 64
  store double %"PF_LKneeSag_FB_R2_z", double* %".374"
  %".376" = getelementptr inbounds double, double* %"M", i64 63
  store double %"PF_LKneeSag_FB_R2_x", double* %".376"
  %".378" = getelementptr inbounds double, double* %"M", i64 80
  store double %"JC_LAnkSag_11", double* %".378"
  %".380" = getelementptr inbounds double, double* %"M", i64 79
  store double %"LF_LAnkSag_LAnkSag_y", double* %".380"
  %".382" = getelementptr inbounds double, double* %"M", i64 78
  store double %"LF_LAnkSag_LKneeSag_y", double* %".382"
  %".384" = getelementptr inbounds double, double* %"M", i64 74
  store double %"LF_LAnkSag_LKneeSag_y", double* %".384"
  %".386" = getelementptr inbounds double, double* %"M", i64 73
  store double %"PF_LAnkSag_FB_R2_z", double* %".386"
  %".388" = getelementptr inbounds double, double* %"M", i64 72
  store double %"PF_LAnkSag_FB_R2_x", double* %".388"
  %".390" = getelementptr inbounds double, double* %"M", i64 2
  store double %"PF_FB_R2_FB_R2_x", double* %".390"
  %".392" = getelementptr inbounds double, double* %"M", i64 11
  store double %"PF_FB_R2_FB_R2_z", double* %".392"
  %".394" = getelementptr inbounds double, double* %"M", i64 3
  store double %"PF_RHipSag_FB_R2_x", double* %".394"
  %".396" = getelementptr inbounds double, double* %"M", i64 12
  store double %"PF_RHipSag_FB_R2_z", double* %".396"
  %".398" = getelementptr inbounds double, double* %"M", i64 21
  store double %"JC_RHipSag_11", double* %".398"
  %".400" = getelementptr inbounds double, double* %"M", i64 4
  store double %"PF_RKneeSag_FB_R2_x", double* %".400"
  %".402" = getelementptr inbounds double, double* %"M", i64 13
  store double %"PF_RKneeSag_FB_R2_z", double* %".402"
  %".404" = getelementptr inbounds double, double* %"M", i64 22
  store double %"LF_RKneeSag_RKneeSag_y", double* %".404"
  %".406" = getelementptr inbounds double, double* %"M", i64 31
  store double %"LF_RKneeSag_RKneeSag_y", double* %".406"
  %".408" = getelementptr inbounds double, double* %"M", i64 5
  store double %"PF_RAnkSag_FB_R2_x", double* %".408"
  %".410" = getelementptr inbounds double, double* %"M", i64 14
  store double %"PF_RAnkSag_FB_R2_z", double* %".410"
  %".412" = getelementptr inbounds double, double* %"M", i64 23
  store double %"LF_RAnkSag_RKneeSag_y", double* %".412"
  %".414" = getelementptr inbounds double, double* %"M", i64 32
  store double %"LF_RAnkSag_RKneeSag_y", double* %".414"
  %".416" = getelementptr inbounds double, double* %"M", i64 41
  store double %"LF_RAnkSag_RAnkSag_y", double* %".416"
  %".418" = getelementptr inbounds double, double* %"M", i64 6
  store double %"PF_LHipSag_FB_R2_x", double* %".418"
  %".420" = getelementptr inbounds double, double* %"M", i64 15
  store double %"PF_LHipSag_FB_R2_z", double* %".420"
  %".422" = getelementptr inbounds double, double* %"M", i64 24
  store double %"JC_LHipSag_11", double* %".422"
  %".424" = getelementptr inbounds double, double* %"M", i64 7
  store double %"PF_LKneeSag_FB_R2_x", double* %".424"
  %".426" = getelementptr inbounds double, double* %"M", i64 16
  store double %"PF_LKneeSag_FB_R2_z", double* %".426"
  %".428" = getelementptr inbounds double, double* %"M", i64 25
  store double %"LF_LKneeSag_LKneeSag_y", double* %".428"
  %".430" = getelementptr inbounds double, double* %"M", i64 61
  store double %"LF_LKneeSag_LKneeSag_y", double* %".430"
  %".432" = getelementptr inbounds double, double* %"M", i64 8
  store double %"PF_LAnkSag_FB_R2_x", double* %".432"
  %".434" = getelementptr inbounds double, double* %"M", i64 17
  store double %"PF_LAnkSag_FB_R2_z", double* %".434"
  %".436" = getelementptr inbounds double, double* %"M", i64 26
  store double %"LF_LAnkSag_LKneeSag_y", double* %".436"
  %".438" = getelementptr inbounds double, double* %"M", i64 62
  store double %"LF_LAnkSag_LKneeSag_y", double* %".438"
  %".440" = getelementptr inbounds double, double* %"M", i64 71
  store double %"LF_LAnkSag_LAnkSag_y", double* %".440"
  %".442" = getelementptr inbounds double, double* %"M", i64 1
  store double              0x0, double* %".442"
  %".444" = getelementptr inbounds double, double* %"M", i64 9
  store double              0x0, double* %".444"
  %".446" = getelementptr inbounds double, double* %"M", i64 33
  store double              0x0, double* %".446"
  %".448" = getelementptr inbounds double, double* %"M", i64 34
  store double              0x0, double* %".448"
  %".450" = getelementptr inbounds double, double* %"M", i64 35
  store double              0x0, double* %".450"
  %".452" = getelementptr inbounds double, double* %"M", i64 42
  store double              0x0, double* %".452"
  %".454" = getelementptr inbounds double, double* %"M", i64 43
  store double              0x0, double* %".454"
  %".456" = getelementptr inbounds double, double* %"M", i64 44
  store double              0x0, double* %".456"
  %".458" = getelementptr inbounds double, double* %"M", i64 51
  store double              0x0, double* %".458"
  %".460" = getelementptr inbounds double, double* %"M", i64 52
  store double              0x0, double* %".460"
  %".462" = getelementptr inbounds double, double* %"M", i64 53
  store double              0x0, double* %".462"
  %".464" = getelementptr inbounds double, double* %"M", i64 57
  store double              0x0, double* %".464"
  %".466" = getelementptr inbounds double, double* %"M", i64 58
  store double              0x0, double* %".466"
  %".468" = getelementptr inbounds double, double* %"M", i64 59
  store double              0x0, double* %".468"
  %".470" = getelementptr inbounds double, double* %"M", i64 66
  store double              0x0, double* %".470"
  %".472" = getelementptr inbounds double, double* %"M", i64 67
  store double              0x0, double* %".472"
  %".474" = getelementptr inbounds double, double* %"M", i64 68
  store double              0x0, double* %".474"
  %".476" = getelementptr inbounds double, double* %"M", i64 75
  store double              0x0, double* %".476"
  %".478" = getelementptr inbounds double, double* %"M", i64 76
  store double              0x0, double* %".478"
  %".480" = getelementptr inbounds double, double* %"M", i64 77
  store double              0x0, double* %".480"
  ret void
}
