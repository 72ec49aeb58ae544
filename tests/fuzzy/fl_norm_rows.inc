check_norm<fz::DrasticProduct>(0.9999995, 0.4, 0.400000000000);
check_norm<fz::NilpotentMinimum>(0.5000003, 0.5, 0.000000000000);
check_norm<fz::NilpotentMaximum>(0.4999997, 0.5, 1.000000000000);
check_norm<fz::DrasticSum>(3e-07, 0.4, 0.400000000000);
check_norm<fz::HamacherSum>(0.9999999, 1.0, 1.000000000000);
