; ModuleID = "mbs_coman_joint_trig_fa774f39da8ee513"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_joint_trig_fa774f39da8ee513"(double* noalias %"q", double* noalias %"trig") noinline nounwind
{
entry:
  %".4" = getelementptr inbounds double, double* %"q", i64 3
  %".5" = load double, double* %".4"
  %"S_FB_R1" = call double @"llvm.sin.f64"(double %".5")
  %".7" = getelementptr inbounds double, double* %"q", i64 3
  %".8" = load double, double* %".7"
  %"C_FB_R1" = call double @"llvm.cos.f64"(double %".8")
  %".10" = getelementptr inbounds double, double* %"q", i64 4
  %".11" = load double, double* %".10"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".11")
  %".13" = getelementptr inbounds double, double* %"q", i64 4
  %".14" = load double, double* %".13"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".14")
  %".16" = getelementptr inbounds double, double* %"q", i64 5
  %".17" = load double, double* %".16"
  %"S_FB_R3" = call double @"llvm.sin.f64"(double %".17")
  %".19" = getelementptr inbounds double, double* %"q", i64 5
  %".20" = load double, double* %".19"
  %"C_FB_R3" = call double @"llvm.cos.f64"(double %".20")
  %".22" = getelementptr inbounds double, double* %"q", i64 6
  %".23" = load double, double* %".22"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".23")
  %".25" = getelementptr inbounds double, double* %"q", i64 6
  %".26" = load double, double* %".25"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".26")
  %".28" = getelementptr inbounds double, double* %"q", i64 7
  %".29" = load double, double* %".28"
  %"S_RHipLat" = call double @"llvm.sin.f64"(double %".29")
  %".31" = getelementptr inbounds double, double* %"q", i64 7
  %".32" = load double, double* %".31"
  %"C_RHipLat" = call double @"llvm.cos.f64"(double %".32")
  %".34" = getelementptr inbounds double, double* %"q", i64 8
  %".35" = load double, double* %".34"
  %"S_RHipYaw" = call double @"llvm.sin.f64"(double %".35")
  %".37" = getelementptr inbounds double, double* %"q", i64 8
  %".38" = load double, double* %".37"
  %"C_RHipYaw" = call double @"llvm.cos.f64"(double %".38")
  %".40" = getelementptr inbounds double, double* %"q", i64 9
  %".41" = load double, double* %".40"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".41")
  %".43" = getelementptr inbounds double, double* %"q", i64 9
  %".44" = load double, double* %".43"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".44")
  %".46" = getelementptr inbounds double, double* %"q", i64 10
  %".47" = load double, double* %".46"
  %"S_RAnkLat" = call double @"llvm.sin.f64"(double %".47")
  %".49" = getelementptr inbounds double, double* %"q", i64 10
  %".50" = load double, double* %".49"
  %"C_RAnkLat" = call double @"llvm.cos.f64"(double %".50")
  %".52" = getelementptr inbounds double, double* %"q", i64 11
  %".53" = load double, double* %".52"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".53")
  %".55" = getelementptr inbounds double, double* %"q", i64 11
  %".56" = load double, double* %".55"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".56")
  %".58" = getelementptr inbounds double, double* %"q", i64 12
  %".59" = load double, double* %".58"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".59")
  %".61" = getelementptr inbounds double, double* %"q", i64 12
  %".62" = load double, double* %".61"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".62")
  %".64" = getelementptr inbounds double, double* %"q", i64 13
  %".65" = load double, double* %".64"
  %"S_LHipLat" = call double @"llvm.sin.f64"(double %".65")
  %".67" = getelementptr inbounds double, double* %"q", i64 13
  %".68" = load double, double* %".67"
  %"C_LHipLat" = call double @"llvm.cos.f64"(double %".68")
  %".70" = getelementptr inbounds double, double* %"q", i64 14
  %".71" = load double, double* %".70"
  %"S_LHipYaw" = call double @"llvm.sin.f64"(double %".71")
  %".73" = getelementptr inbounds double, double* %"q", i64 14
  %".74" = load double, double* %".73"
  %"C_LHipYaw" = call double @"llvm.cos.f64"(double %".74")
  %".76" = getelementptr inbounds double, double* %"q", i64 15
  %".77" = load double, double* %".76"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".77")
  %".79" = getelementptr inbounds double, double* %"q", i64 15
  %".80" = load double, double* %".79"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".80")
  %".82" = getelementptr inbounds double, double* %"q", i64 16
  %".83" = load double, double* %".82"
  %"S_LAnkLat" = call double @"llvm.sin.f64"(double %".83")
  %".85" = getelementptr inbounds double, double* %"q", i64 16
  %".86" = load double, double* %".85"
  %"C_LAnkLat" = call double @"llvm.cos.f64"(double %".86")
  %".88" = getelementptr inbounds double, double* %"q", i64 17
  %".89" = load double, double* %".88"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".89")
  %".91" = getelementptr inbounds double, double* %"q", i64 17
  %".92" = load double, double* %".91"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".92")
  %".94" = getelementptr inbounds double, double* %"q", i64 18
  %".95" = load double, double* %".94"
  %"S_WaistLat" = call double @"llvm.sin.f64"(double %".95")
  %".97" = getelementptr inbounds double, double* %"q", i64 18
  %".98" = load double, double* %".97"
  %"C_WaistLat" = call double @"llvm.cos.f64"(double %".98")
  %".100" = getelementptr inbounds double, double* %"q", i64 19
  %".101" = load double, double* %".100"
  %"S_WaistSag" = call double @"llvm.sin.f64"(double %".101")
  %".103" = getelementptr inbounds double, double* %"q", i64 19
  %".104" = load double, double* %".103"
  %"C_WaistSag" = call double @"llvm.cos.f64"(double %".104")
  %".106" = getelementptr inbounds double, double* %"q", i64 20
  %".107" = load double, double* %".106"
  %"S_WaistYaw" = call double @"llvm.sin.f64"(double %".107")
  %".109" = getelementptr inbounds double, double* %"q", i64 20
  %".110" = load double, double* %".109"
  %"C_WaistYaw" = call double @"llvm.cos.f64"(double %".110")
  %".112" = getelementptr inbounds double, double* %"q", i64 21
  %".113" = load double, double* %".112"
  %"S_RShSag" = call double @"llvm.sin.f64"(double %".113")
  %".115" = getelementptr inbounds double, double* %"q", i64 21
  %".116" = load double, double* %".115"
  %"C_RShSag" = call double @"llvm.cos.f64"(double %".116")
  %".118" = getelementptr inbounds double, double* %"q", i64 22
  %".119" = load double, double* %".118"
  %"S_RShLat" = call double @"llvm.sin.f64"(double %".119")
  %".121" = getelementptr inbounds double, double* %"q", i64 22
  %".122" = load double, double* %".121"
  %"C_RShLat" = call double @"llvm.cos.f64"(double %".122")
  %".124" = getelementptr inbounds double, double* %"q", i64 23
  %".125" = load double, double* %".124"
  %"S_RShYaw" = call double @"llvm.sin.f64"(double %".125")
  %".127" = getelementptr inbounds double, double* %"q", i64 23
  %".128" = load double, double* %".127"
  %"C_RShYaw" = call double @"llvm.cos.f64"(double %".128")
  %".130" = getelementptr inbounds double, double* %"q", i64 24
  %".131" = load double, double* %".130"
  %"S_RElbj" = call double @"llvm.sin.f64"(double %".131")
  %".133" = getelementptr inbounds double, double* %"q", i64 24
  %".134" = load double, double* %".133"
  %"C_RElbj" = call double @"llvm.cos.f64"(double %".134")
  %".136" = getelementptr inbounds double, double* %"q", i64 25
  %".137" = load double, double* %".136"
  %"S_LShSag" = call double @"llvm.sin.f64"(double %".137")
  %".139" = getelementptr inbounds double, double* %"q", i64 25
  %".140" = load double, double* %".139"
  %"C_LShSag" = call double @"llvm.cos.f64"(double %".140")
  %".142" = getelementptr inbounds double, double* %"q", i64 26
  %".143" = load double, double* %".142"
  %"S_LShLat" = call double @"llvm.sin.f64"(double %".143")
  %".145" = getelementptr inbounds double, double* %"q", i64 26
  %".146" = load double, double* %".145"
  %"C_LShLat" = call double @"llvm.cos.f64"(double %".146")
  %".148" = getelementptr inbounds double, double* %"q", i64 27
  %".149" = load double, double* %".148"
  %"S_LShYaw" = call double @"llvm.sin.f64"(double %".149")
  %".151" = getelementptr inbounds double, double* %"q", i64 27
  %".152" = load double, double* %".151"
  %"C_LShYaw" = call double @"llvm.cos.f64"(double %".152")
  %".154" = getelementptr inbounds double, double* %"q", i64 28
  %".155" = load double, double* %".154"
  %"S_LElbj" = call double @"llvm.sin.f64"(double %".155")
  %".157" = getelementptr inbounds double, double* %"q", i64 28
  %".158" = load double, double* %".157"
  %"C_LElbj" = call double @"llvm.cos.f64"(double %".158")
  %".160" = getelementptr inbounds double, double* %"trig", i64 3
  store double %"S_FB_R1", double* %".160"
  %".162" = getelementptr inbounds double, double* %"trig", i64 32
  store double %"C_FB_R1", double* %".162"
  %".164" = getelementptr inbounds double, double* %"trig", i64 4
  store double %"S_FB_R2", double* %".164"
  %".166" = getelementptr inbounds double, double* %"trig", i64 33
  store double %"C_FB_R2", double* %".166"
  %".168" = getelementptr inbounds double, double* %"trig", i64 5
  store double %"S_FB_R3", double* %".168"
  %".170" = getelementptr inbounds double, double* %"trig", i64 34
  store double %"C_FB_R3", double* %".170"
  %".172" = getelementptr inbounds double, double* %"trig", i64 6
  store double %"S_RHipSag", double* %".172"
  %".174" = getelementptr inbounds double, double* %"trig", i64 35
  store double %"C_RHipSag", double* %".174"
  %".176" = getelementptr inbounds double, double* %"trig", i64 7
  store double %"S_RHipLat", double* %".176"
  %".178" = getelementptr inbounds double, double* %"trig", i64 36
  store double %"C_RHipLat", double* %".178"
  %".180" = getelementptr inbounds double, double* %"trig", i64 8
  store double %"S_RHipYaw", double* %".180"
  %".182" = getelementptr inbounds double, double* %"trig", i64 37
  store double %"C_RHipYaw", double* %".182"
  %".184" = getelementptr inbounds double, double* %"trig", i64 9
  store double %"S_RKneeSag", double* %".184"
  %".186" = getelementptr inbounds double, double* %"trig", i64 38
  store double %"C_RKneeSag", double* %".186"
  %".188" = getelementptr inbounds double, double* %"trig", i64 10
  store double %"S_RAnkLat", double* %".188"
  %".190" = getelementptr inbounds double, double* %"trig", i64 39
  store double %"C_RAnkLat", double* %".190"
  %".192" = getelementptr inbounds double, double* %"trig", i64 11
  store double %"S_RAnkSag", double* %".192"
  %".194" = getelementptr inbounds double, double* %"trig", i64 40
  store double %"C_RAnkSag", double* %".194"
  %".196" = getelementptr inbounds double, double* %"trig", i64 12
  store double %"S_LHipSag", double* %".196"
  %".198" = getelementptr inbounds double, double* %"trig", i64 41
  store double %"C_LHipSag", double* %".198"
  %".200" = getelementptr inbounds double, double* %"trig", i64 13
  store double %"S_LHipLat", double* %".200"
  %".202" = getelementptr inbounds double, double* %"trig", i64 42
  store double %"C_LHipLat", double* %".202"
  %".204" = getelementptr inbounds double, double* %"trig", i64 14
  store double %"S_LHipYaw", double* %".204"
  %".206" = getelementptr inbounds double, double* %"trig", i64 43
  store double %"C_LHipYaw", double* %".206"
  %".208" = getelementptr inbounds double, double* %"trig", i64 15
  store double %"S_LKneeSag", double* %".208"
  %".210" = getelementptr inbounds double, double* %"trig", i64 44
  store double %"C_LKneeSag", double* %".210"
  %".212" = getelementptr inbounds double, double* %"trig", i64 16
  store double %"S_LAnkLat", double* %".212"
  %".214" = getelementptr inbounds double, double* %"trig", i64 45
  store double %"C_LAnkLat", double* %".214"
  %".216" = getelementptr inbounds double, double* %"trig", i64 17
  store double %"S_LAnkSag", double* %".216"
  %".218" = getelementptr inbounds double, double* %"trig", i64 46
  store double %"C_LAnkSag", double* %".218"
  %".220" = getelementptr inbounds double, double* %"trig", i64 18
  store double %"S_WaistLat", double* %".220"
  %".222" = getelementptr inbounds double, double* %"trig", i64 47
  store double %"C_WaistLat", double* %".222"
  %".224" = getelementptr inbounds double, double* %"trig", i64 19
  store double %"S_WaistSag", double* %".224"
  %".226" = getelementptr inbounds double, double* %"trig", i64 48
  store double %"C_WaistSag", double* %".226"
  %".228" = getelementptr inbounds double, double* %"trig", i64 20
  store double %"S_WaistYaw", double* %".228"
  %".230" = getelementptr inbounds double, double* %"trig", i64 49
  store double %"C_WaistYaw", double* %".230"
  %".232" = getelementptr inbounds double, double* %"trig", i64 21
  store double %"S_RShSag", double* %".232"
  %".234" = getelementptr inbounds double, double* %"trig", i64 50
  store double %"C_RShSag", double* %".234"
  %".236" = getelementptr inbounds double, double* %"trig", i64 22
  store double %"S_RShLat", double* %".236"
  %".238" = getelementptr inbounds double, double* %"trig", i64 51
  store double %"C_RShLat", double* %".238"
  %".240" = getelementptr inbounds double, double* %"trig", i64 23
  store double %"S_RShYaw", double* %".240"
  %".242" = getelementptr inbounds double, double* %"trig", i64 52
  store double %"C_RShYaw", double* %".242"
  %".244" = getelementptr inbounds double, double* %"trig", i64 24
  store double %"S_RElbj", double* %".244"
  %".246" = getelementptr inbounds double, double* %"trig", i64 53
  store double %"C_RElbj", double* %".246"
  %".248" = getelementptr inbounds double, double* %"trig", i64 25
  store double %"S_LShSag", double* %".248"
  %".250" = getelementptr inbounds double, double* %"trig", i64 54
  store double %"C_LShSag", double* %".250"
  %".252" = getelementptr inbounds double, double* %"trig", i64 26
  store double %"S_LShLat", double* %".252"
  %".254" = getelementptr inbounds double, double* %"trig", i64 55
  store double %"C_LShLat", double* %".254"
  %".256" = getelementptr inbounds double, double* %"trig", i64 27
  store double %"S_LShYaw", double* %".256"
  %".258" = getelementptr inbounds double, double* %"trig", i64 56
  store double %"C_LShYaw", double* %".258"
  %".260" = getelementptr inbounds double, double* %"trig", i64 28
  store double %"S_LElbj", double* %".260"
  %".262" = getelementptr inbounds double, double* %"trig", i64 57
  store double %"C_LElbj", double* %".262"
  ret void
}

declare double @"llvm.sin.f64"(double %".1")

declare double @"llvm.cos.f64"(double %".1")
