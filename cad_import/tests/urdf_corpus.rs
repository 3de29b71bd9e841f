//! The URDF corpus (`tests/data/urdf_corpus`): real descriptions of public
//! robot-description packages, and small hand-written files where Lagrange and
//! urdfdom may disagree. `manifest.tsv` there gives urdfdom's verdict on each.
//!
//! [`TABLE`] says what importing each file gives: the degrees of freedom and every
//! warning (kind and `line:column`), or the error. Meshes are not in the corpus, so
//! each mesh gives one [`WarningKind::MissingMesh`] (counted, not located). A file
//! without a row, or a row without a file, fails. On a mismatch the message prints
//! the row the import gives, to compare with the table.
//!
//! Every file that opens is then simulated (1000 steps under zero torque, 1000 under
//! the PD controller holding the initial pose): no panic, and a finite state
//! throughout, except for the physically invalid models listed in [`DIVERGES`]
//! (which must stop with a clean error).

use std::collections::{BTreeMap, BTreeSet};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use lagrange::simulate::{Command, Controller, Gains, Integrator, SimState, Simulator};
use lagrange::{Data, Model, crba};
use lagrange_cad::urdf::{UrdfOptions, load};
use lagrange_cad::{Geometry, ImportError, Robot, WarningKind, WarningKind::MissingMesh};
use nalgebra::DVector;

/// What importing a file gives.
#[derive(Debug)]
enum Outcome {
    /// The import succeeds.
    Opens {
        /// Moving joints.
        dof: usize,
        /// How many meshes are missing (one warning each).
        missing_meshes: usize,
        /// Every other warning, by kind (in the order each kind first appears)
        /// with the `line:column` of each, in the report's order:
        /// `"NoInertial 12:3 40:3; Mimic 77:5"`.
        warnings: &'static str,
    },
    /// The import fails at `at` (`line:column`) with the message `says` (after
    /// `file:line:column: `).
    Refused { at: &'static str, says: &'static str },
}

use Outcome::*;

/// Corpus folder.
fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/urdf_corpus")
}

/// Every file of the corpus → what importing it gives (paths below the corpus folder).
const TABLE: &[(&str, Outcome)] = &[
    (
        "example-robot-data/robots/a1_description/urdf/a1.urdf",
        Opens { dof: 12, missing_meshes: 13, warnings: "NoInertial 12:3" },
    ),
    (
        "example-robot-data/robots/alexander_description/urdf/alexander_v1.lowerBodyOnly.urdf",
        Opens { dof: 13, missing_meshes: 14, warnings: "" },
    ),
    (
        "example-robot-data/robots/allegro_hand_description/urdf/allegro_left_hand.urdf",
        Opens { dof: 16, missing_meshes: 21, warnings: "InertiaDefect 140:5 278:5 416:5 562:5" },
    ),
    (
        "example-robot-data/robots/allegro_hand_description/urdf/allegro_right_hand.urdf",
        Opens { dof: 16, missing_meshes: 21, warnings: "InertiaDefect 140:5 278:5 416:5 562:5" },
    ),
    (
        "example-robot-data/robots/anymal_b_simple_description/robots/anymal-kinova.urdf",
        Opens {
            dof: 18,
            missing_meshes: 47,
            warnings: "InertiaDefect 103:5 103:5; UnknownAttribute 159:12 159:32 159:57 206:12 206:32 206:57 238:12 238:32 238:57 342:12 342:32 342:57 389:12 389:32 389:57 421:12 421:32 421:57 525:12 525:32 525:57 572:12 572:32 572:57 604:12 604:32 604:57 708:12 708:32 708:57 755:12 755:32 755:57 787:12 787:32 787:57; UnknownElement 291:5 474:5 657:5 840:5; Material 1236:7 1273:7 1310:7 1347:7; Transmission 1260:5 1297:5 1334:5 1371:5",
        },
    ),
    (
        "example-robot-data/robots/anymal_b_simple_description/robots/anymal.urdf",
        Opens {
            dof: 12,
            missing_meshes: 17,
            warnings: "InertiaDefect 103:5 103:5; UnknownAttribute 159:12 159:32 159:57 206:12 206:32 206:57 238:12 238:32 238:57 342:12 342:32 342:57 389:12 389:32 389:57 421:12 421:32 421:57 525:12 525:32 525:57 572:12 572:32 572:57 604:12 604:32 604:57 708:12 708:32 708:57 755:12 755:32 755:57 787:12 787:32 787:57; UnknownElement 291:5 474:5 657:5 840:5",
        },
    ),
    (
        "example-robot-data/robots/anymal_c_simple_description/urdf/anymal.urdf",
        Opens {
            dof: 12,
            missing_meshes: 45,
            warnings: "NoInertial 8:5; UnknownElement 46:9; InertiaDefect 200:9 351:9 524:9 602:9 1701:9 1701:9",
        },
    ),
    (
        "example-robot-data/robots/asr_twodof_description/urdf/TwoDofs.urdf",
        Opens { dof: 2, missing_meshes: 7, warnings: "NoInertial 5:5" },
    ),
    (
        "example-robot-data/robots/b1_description/urdf/b1-z1.urdf",
        Opens { dof: 19, missing_meshes: 24, warnings: "InertiaDefect 20:5 20:5" },
    ),
    (
        "example-robot-data/robots/b1_description/urdf/b1.urdf",
        Opens { dof: 12, missing_meshes: 13, warnings: "InertiaDefect 14:5 14:5" },
    ),
    (
        "example-robot-data/robots/baxter_description/urdf/baxter.urdf",
        Opens {
            dof: 19,
            missing_meshes: 30,
            warnings: "NoInertial 7:3; InertiaDefect 1157:5 1355:5; Mimic 1177:5 1375:5",
        },
    ),
    (
        "example-robot-data/robots/bolt_description/robots/bolt.urdf",
        Opens {
            dof: 6,
            missing_meshes: 18,
            warnings: "UnknownElement 37:5 92:5 135:5 180:5 225:5 277:5 320:5 365:5 410:5; InertiaDefect 199:5 384:5",
        },
    ),
    (
        "example-robot-data/robots/borinot_description/urdf/borinot_flying_arm_2.urdf",
        Opens { dof: 2, missing_meshes: 6, warnings: "" },
    ),
    (
        "example-robot-data/robots/centauro_description/urdf/centauro.urdf",
        Opens {
            dof: 39,
            missing_meshes: 82,
            warnings: "NoInertial 48:3 487:3 530:3 648:3 682:3 854:3 1042:3 1230:3 1418:3; ZeroWidthLimits 828:5 1016:5 1204:5 1392:5",
        },
    ),
    (
        "example-robot-data/robots/double_pendulum_description/urdf/double_pendulum.urdf",
        Opens { dof: 2, missing_meshes: 6, warnings: "NoLimitValue 99:5 99:5 159:5 159:5; ZeroWidthLimits 99:5 159:5" },
    ),
    (
        "example-robot-data/robots/double_pendulum_description/urdf/double_pendulum_continuous.urdf",
        Opens { dof: 2, missing_meshes: 6, warnings: "NoLimitValue 99:5 99:5 159:5 159:5; IgnoredLimits 99:5 159:5" },
    ),
    (
        "example-robot-data/robots/double_pendulum_description/urdf/double_pendulum_simple.urdf",
        Opens { dof: 2, missing_meshes: 0, warnings: "NoLimitValue 94:5 94:5 152:5 152:5; ZeroWidthLimits 94:5 152:5" },
    ),
    (
        "example-robot-data/robots/finger_edu_description/robots/finger_edu.urdf",
        Opens { dof: 3, missing_meshes: 14, warnings: "InertiaDefect 164:5" },
    ),
    (
        "example-robot-data/robots/g1_description/urdf/g1_29dof_rev_1_0.urdf",
        Opens {
            dof: 29,
            missing_meshes: 59,
            warnings: "NoInertial 544:3 551:3 559:3 567:3; UnknownAttribute 764:51 972:52",
        },
    ),
    (
        "example-robot-data/robots/g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf",
        Opens { dof: 43, missing_meshes: 87, warnings: "NoInertial 544:3 551:3 559:3 567:3" },
    ),
    (
        "example-robot-data/robots/go1_description/urdf/go1.urdf",
        Opens { dof: 12, missing_meshes: 21, warnings: "InertiaDefect 17:5 17:5" },
    ),
    (
        "example-robot-data/robots/go2_description/urdf/go2.urdf",
        Opens { dof: 12, missing_meshes: 36, warnings: "UnknownAttribute 260:18 494:18 736:18 978:18" },
    ),
    (
        "example-robot-data/robots/hector_description/robots/quadrotor_base.urdf",
        Opens { dof: 0, missing_meshes: 2, warnings: "" },
    ),
    (
        "example-robot-data/robots/hextilt_description/urdf/hextilt_flying_arm_5.urdf",
        Opens { dof: 5, missing_meshes: 14, warnings: "" },
    ),
    (
        "example-robot-data/robots/human_description/robots/human.urdf",
        Opens {
            dof: 36,
            missing_meshes: 23,
            warnings: "NoInertial 32:5 40:5 97:5 127:5 157:5 165:5 198:5 206:5 256:5 264:5 300:5 336:5 380:5 388:5 424:5 460:5 490:5 498:5 555:5; MasslessMovingLink 32:5 40:5 97:5 127:5 157:5 165:5 198:5 206:5 256:5 264:5 300:5 336:5 380:5 388:5 424:5 460:5 490:5 498:5 555:5",
        },
    ),
    (
        "example-robot-data/robots/hyq_description/robots/hyq_no_sensors.urdf",
        Opens {
            dof: 12,
            missing_meshes: 22,
            warnings: "InertiaDefect 82:5 82:5 221:5 221:5 436:5 436:5 651:5 651:5 866:5 866:5 984:5; UnknownElement 216:5 431:5 646:5 861:5; Material 994:7",
        },
    ),
    (
        "example-robot-data/robots/icub_description/robots/icub.urdf",
        Opens {
            dof: 32,
            missing_meshes: 56,
            warnings: "EmptyElement 21:17 58:17 88:17 125:17 155:17 192:17 222:17 245:17 275:17 298:17 321:17 358:17 388:17 418:17 441:17 464:17 501:17 531:17 568:17 598:17 621:17 651:17 674:17 697:17 734:17 764:17 794:17 824:17; InertiaDefect 47:9 47:9 100:9 100:9 400:9 407:9 430:9 453:9 476:9 476:9 587:9 610:9 610:9 640:9 640:9 753:9 753:9 776:9 783:9 806:9",
        },
    ),
    (
        "example-robot-data/robots/icub_description/robots/icub_reduced.urdf",
        Opens {
            dof: 29,
            missing_meshes: 56,
            warnings: "EmptyElement 21:17 58:17 88:17 125:17 155:17 192:17 222:17 245:17 275:17 298:17 321:17 358:17 388:17 418:17 441:17 464:17 501:17 531:17 568:17 598:17 621:17 651:17 674:17 697:17 734:17 764:17 794:17 824:17; InertiaDefect 47:9 47:9 100:9 100:9 400:9 407:9 430:9 453:9 476:9 476:9 587:9 610:9 610:9 640:9 640:9 753:9 753:9 776:9 783:9 806:9",
        },
    ),
    (
        "example-robot-data/robots/iris_description/robots/iris.urdf",
        Opens { dof: 4, missing_meshes: 5, warnings: "NoLimitValue 15:5 15:5 22:5 22:5 29:5 29:5 36:5 36:5" },
    ),
    (
        "example-robot-data/robots/iris_description/robots/iris_simple.urdf",
        Opens { dof: 0, missing_meshes: 5, warnings: "" },
    ),
    (
        "example-robot-data/robots/kinova_description/robots/kinova.urdf",
        Opens {
            dof: 6,
            missing_meshes: 28,
            warnings: "IgnoredLimits 104:9 233:9 319:9; Material 353:13 390:13 427:13 464:13; Transmission 377:9 414:9 451:9 488:9",
        },
    ),
    (
        "example-robot-data/robots/laikago_description/urdf/laikago.urdf",
        Opens { dof: 12, missing_meshes: 13, warnings: "" },
    ),
    (
        "example-robot-data/robots/panda_description/urdf/panda.urdf",
        Opens {
            dof: 9,
            missing_meshes: 20,
            warnings: "UnknownAttribute 48:19 48:25 48:65 48:80 74:19 74:25 74:65 74:80 100:19 100:25 100:65 100:80 126:19 126:25 126:65 126:80 152:19 152:25 152:65 152:80 178:19 178:25 178:65 178:80 204:19 204:25 204:65 204:80; Mimic 348:9",
        },
    ),
    (
        "example-robot-data/robots/panda_description/urdf/panda_collision.urdf",
        Opens {
            dof: 9,
            missing_meshes: 11,
            warnings: "UnknownAttribute 74:19 74:25 74:65 74:80 113:19 113:25 113:65 113:80 152:19 152:25 152:65 152:80 191:19 191:25 191:65 191:80 248:19 248:25 248:65 248:80 287:19 287:25 287:65 287:80 344:19 344:25 344:65 344:80; Mimic 483:9",
        },
    ),
    (
        "example-robot-data/robots/pr2_description/urdf/pr2.urdf",
        Opens {
            dof: 30,
            missing_meshes: 76,
            warnings: "UnknownAttribute 110:32 920:42 1067:44 1232:32; Transmission 174:5 209:5 244:5 277:5 312:5 347:5 380:5 415:5 450:5 483:5 518:5 553:5 1713:3 2129:3 2577:3 2993:3; InertiaDefect 782:5 873:5; NoInertial 920:3 944:3 1000:3 1067:3 1091:3 1147:3 1751:3 1775:3 2101:3 2615:3 2639:3 2965:3 3031:3 3087:3; UnknownElement 1714:5 1715:5 1716:5 1717:5 1742:7 1802:7 1832:7 1912:7 1942:7 2131:5 2134:5 2135:5 2136:5 2137:5 2138:5 2139:5 2140:5 2578:5 2579:5 2580:5 2581:5 2606:7 2666:7 2696:7 2776:7 2806:7 2995:5 2998:5 2999:5 3000:5 3001:5 3002:5 3003:5 3004:5; Mimic 1810:5 1839:5 1848:5 1890:5 1920:5 2674:5 2703:5 2712:5 2754:5 2784:5",
        },
    ),
    (
        "example-robot-data/robots/quadruped_description/urdf/quadruped.urdf",
        Opens {
            dof: 8,
            missing_meshes: 13,
            warnings: "ZeroWidthLimits 65:5 162:5 259:5 356:5; UnknownElement 71:5 103:5 168:5 200:5 265:5 297:5 362:5 394:5; InertiaDefect 123:5 220:5 317:5 414:5",
        },
    ),
    (
        "example-robot-data/robots/romeo_description/urdf/romeo.urdf",
        Opens {
            dof: 55,
            missing_meshes: 88,
            warnings: "MasslessMovingLink 987:3 1006:3 1025:3 1044:3 1063:3 1082:3 1101:3 1120:3 1139:3 1158:3 1177:3 1196:3 1215:3 1234:3 1253:3 1272:3 1291:3 1310:3 1329:3 1348:3 1367:3 1386:3 1405:3 1424:3; NoLimitValue 1449:5 1449:5 1456:5 1456:5 1463:5 1463:5 1472:5 1472:5 1481:5 1481:5 1490:5 1490:5 1499:5 1499:5 1508:5 1508:5 1517:5 1517:5 1526:5 1526:5 1535:5 1535:5 1544:5 1544:5 1553:5 1553:5 1562:5 1562:5 1571:5 1571:5 1580:5 1580:5 1589:5 1589:5 1598:5 1598:5 1607:5 1607:5 1616:5 1616:5 1625:5 1625:5 1634:5 1634:5 1643:5 1643:5 1652:5 1652:5; Mimic 1465:5 1474:5 1483:5 1492:5 1501:5 1510:5 1519:5 1528:5 1537:5 1546:5 1555:5 1564:5 1573:5 1582:5 1591:5 1600:5 1609:5 1618:5 1627:5 1636:5 1645:5 1654:5",
        },
    ),
    (
        "example-robot-data/robots/romeo_description/urdf/romeo_laas_small.urdf",
        Opens {
            dof: 33,
            missing_meshes: 20,
            warnings: "EmptyElement 3:9 175:17 199:17 223:17 247:17 271:17 288:17 305:17 322:17 339:17 370:17 387:17 411:17 442:17 459:17 483:17 507:17 531:17 548:17 565:17 582:17; NoInertial 6:5 7:5 8:5 9:5 10:5 11:5 12:5 20:5 21:5 29:5 30:5 38:5 39:5 40:5 41:5 42:5 43:5 44:5 45:5 46:5 47:5 55:5 63:5 64:5 72:5 80:5 88:5 96:5 97:5 105:5 106:5 107:5 108:5 109:5 110:5 111:5 112:5 113:5 114:5 122:5 130:5 131:5 139:5 147:5 155:5 587:5 595:5 596:5 1109:5 1115:5 1121:5; MasslessMovingLink 46:5 113:5; InertiaDefect 236:9 260:9 328:9 328:9 359:9 359:9 431:9 431:9",
        },
    ),
    (
        "example-robot-data/robots/romeo_description/urdf/romeo_small.urdf",
        Opens {
            dof: 31,
            missing_meshes: 40,
            warnings: "NoInertial 90:3 210:3 330:3 331:3 674:3 680:3 686:3 692:3 698:3 704:3 710:3 716:3 722:3 728:3 734:3 740:3 746:3 752:3 758:3 764:3 770:3 776:3 782:3 788:3 799:3 805:3; InertiaDefect 548:5 586:5",
        },
    ),
    (
        "example-robot-data/robots/simple_humanoid_description/urdf/simple_humanoid.urdf",
        Opens { dof: 29, missing_meshes: 1, warnings: "NoInertial 8:3; UnknownElement 27:5" },
    ),
    (
        "example-robot-data/robots/simple_humanoid_description/urdf/simple_humanoid_classical.urdf",
        Opens { dof: 29, missing_meshes: 0, warnings: "NoInertial 8:3" },
    ),
    (
        "example-robot-data/robots/so_arm_description/urdf/so100.urdf",
        Opens { dof: 6, missing_meshes: 18, warnings: "" },
    ),
    (
        "example-robot-data/robots/so_arm_description/urdf/so101.urdf",
        Opens { dof: 6, missing_meshes: 34, warnings: "UnknownElement 294:5; InertiaDefect 295:5" },
    ),
    (
        "example-robot-data/robots/solo_description/robots/solo.urdf",
        Opens {
            dof: 8,
            missing_meshes: 26,
            warnings: "UnknownElement 37:5 82:5 127:5 172:5 217:5 262:5 307:5 352:5 397:5 442:5 487:5 532:5 577:5",
        },
    ),
    (
        "example-robot-data/robots/solo_description/robots/solo12.urdf",
        Opens {
            dof: 12,
            missing_meshes: 34,
            warnings: "UnknownElement 37:5 121:5 166:5 211:5 295:5 340:5 385:5 469:5 514:5 559:5 643:5 688:5 733:5",
        },
    ),
    (
        "example-robot-data/robots/talos_data/robots/talos_full_v2.urdf",
        Opens {
            dof: 44,
            missing_meshes: 95,
            warnings: "Transmission 150:3 150:3 428:3 428:3 754:3 754:3 1124:3 1124:3; UnknownElement 153:7 157:7 161:7 162:7 168:7 169:7 431:7 435:7 439:7 440:7 446:7 447:7 749:7 757:7 761:7 765:7 766:7 772:7 773:7 785:7 796:7 807:7 818:7 1119:7 1127:7 1131:7 1135:7 1136:7 1142:7 1143:7 1155:7 1166:7 1177:7 1188:7; Material 278:7; InertiaDefect 295:5 1225:5 1281:5; Mimic 1385:5 1413:5 1441:5 1469:5 1497:5 1525:5 1738:5 1766:5 1794:5 1822:5 1850:5 1878:5",
        },
    ),
    (
        "example-robot-data/robots/talos_data/robots/talos_full_v2_box.urdf",
        Opens {
            dof: 44,
            missing_meshes: 93,
            warnings: "Transmission 150:3 150:3 428:3 428:3 754:3 754:3 1124:3 1124:3; UnknownElement 153:7 157:7 161:7 162:7 168:7 169:7 431:7 435:7 439:7 440:7 446:7 447:7 749:7 757:7 761:7 765:7 766:7 772:7 773:7 785:7 796:7 807:7 818:7 1119:7 1127:7 1131:7 1135:7 1136:7 1142:7 1143:7 1155:7 1166:7 1177:7 1188:7; Material 278:7; InertiaDefect 295:5 1225:5 1281:5; Mimic 1385:5 1413:5 1441:5 1469:5 1497:5 1525:5 1738:5 1766:5 1794:5 1822:5 1850:5 1878:5",
        },
    ),
    (
        "example-robot-data/robots/talos_data/robots/talos_left_arm.urdf",
        Opens {
            dof: 7,
            missing_meshes: 30,
            warnings: "Transmission 322:3 322:3 353:5; UnknownElement 325:7 329:7 333:7 334:7 340:7 341:7; InertiaDefect 407:5 434:5; MimicIgnored 539:5 567:5 595:5 623:5 651:5 679:5",
        },
    ),
    (
        "example-robot-data/robots/talos_data/robots/talos_reduced.urdf",
        Opens {
            dof: 32,
            missing_meshes: 94,
            warnings: "Transmission 168:3 168:3 433:3 433:3 761:3 761:3 1130:3 1130:3; UnknownElement 171:7 175:7 179:7 180:7 186:7 187:7 436:7 440:7 444:7 445:7 451:7 452:7 764:7 768:7 772:7 773:7 779:7 780:7 1133:7 1137:7 1141:7 1142:7 1148:7 1149:7; InertiaDefect 305:5 1200:5 1227:5 1254:5 1281:5; MimicIgnored 1386:5 1414:5 1442:5 1470:5 1498:5 1526:5 1741:5 1769:5 1797:5 1825:5 1853:5 1881:5",
        },
    ),
    (
        "example-robot-data/robots/talos_data/robots/talos_reduced_box.urdf",
        Opens {
            dof: 32,
            missing_meshes: 92,
            warnings: "Transmission 168:3 168:3 444:3 444:3 787:3 787:3 1171:3 1171:3; UnknownElement 171:7 175:7 179:7 180:7 186:7 187:7 447:7 451:7 455:7 456:7 462:7 463:7 790:7 794:7 798:7 799:7 805:7 806:7 1174:7 1178:7 1182:7 1183:7 1189:7 1190:7; InertiaDefect 316:5 1241:5 1268:5 1295:5 1322:5; MimicIgnored 1427:5 1455:5 1483:5 1511:5 1539:5 1567:5 1782:5 1810:5 1838:5 1866:5 1894:5 1922:5",
        },
    ),
    (
        "example-robot-data/robots/talos_data/robots/talos_reduced_corrected.urdf",
        Opens {
            dof: 32,
            missing_meshes: 94,
            warnings: "Transmission 165:3 165:3 430:3 430:3 758:3 758:3 1127:3 1127:3; UnknownElement 168:7 172:7 176:7 177:7 183:7 184:7 433:7 437:7 441:7 442:7 448:7 449:7 761:7 765:7 769:7 770:7 776:7 777:7 1130:7 1134:7 1138:7 1139:7 1145:7 1146:7; InertiaDefect 302:5 1197:5 1224:5 1251:5 1278:5; Material 1233:7 1287:7; MimicIgnored 1383:5 1411:5 1439:5 1467:5 1495:5 1523:5 1738:5 1766:5 1794:5 1822:5 1850:5 1878:5",
        },
    ),
    (
        "example-robot-data/robots/tiago_description/robots/tiago.urdf",
        Opens {
            dof: 48,
            missing_meshes: 76,
            warnings: "InertiaDefect 176:5 176:5 205:5 205:5 1288:5 3138:5 3165:5; UnknownElement 817:7 857:7 1252:7 1260:7 1264:7 1268:7 1269:7 1273:7 1276:7 1277:7 1281:7 1317:7 1329:7 1341:7 1353:7 2596:7 2597:7 2608:7 2609:7 2619:7 2620:7 2631:7 2632:7 2642:7 2643:7 2654:7 2655:7 2666:7 2667:7 2677:7 2678:7 2689:7 2690:7 2700:7 2701:7 2712:7 2713:7 2723:7 2724:7 2735:7 2736:7 2747:7 2748:7 2758:7 2759:7 2770:7 2771:7 2781:7 2782:7 2793:7 2794:7 2804:7 2805:7 2816:7 2817:7 2828:7 2829:7 2839:7 2840:7 2851:7 2852:7 2862:7 2863:7 2874:7 2875:7 2885:7 2886:7 2897:7 2898:7 2909:7 2910:7 2920:7 2921:7 2932:7 2933:7 2943:7 2944:7 2955:7 2956:7 2966:7 2967:7; Transmission 1257:3 1257:3",
        },
    ),
    (
        "example-robot-data/robots/tiago_description/robots/tiago_dual.urdf",
        Opens {
            dof: 101,
            missing_meshes: 129,
            warnings: "InertiaDefect 176:5 176:5 205:5 205:5 1373:5 1448:5 1475:5 3575:5 3650:5 3677:5; UnknownElement 301:5 302:5 376:5 377:5 898:7 938:7 1334:7 1343:7 1347:7 1351:7 1352:7 1357:7 1360:7 1361:7 1366:7 1402:7 1414:7 1426:7 1438:7 2735:7 2736:7 2747:7 2748:7 2758:7 2759:7 2770:7 2771:7 2781:7 2782:7 2793:7 2794:7 2805:7 2806:7 2816:7 2817:7 2828:7 2829:7 2839:7 2840:7 2851:7 2852:7 2862:7 2863:7 2874:7 2875:7 2886:7 2887:7 2897:7 2898:7 2909:7 2910:7 2920:7 2921:7 2932:7 2933:7 2943:7 2944:7 2955:7 2956:7 2967:7 2968:7 2978:7 2979:7 2990:7 2991:7 3001:7 3002:7 3013:7 3014:7 3024:7 3025:7 3036:7 3037:7 3048:7 3049:7 3059:7 3060:7 3071:7 3072:7 3082:7 3083:7 3094:7 3095:7 3105:7 3106:7 3536:7 3545:7 3549:7 3553:7 3554:7 3559:7 3562:7 3563:7 3568:7 3604:7 3616:7 3628:7 3640:7 4937:7 4938:7 4949:7 4950:7 4960:7 4961:7 4972:7 4973:7 4983:7 4984:7 4995:7 4996:7 5007:7 5008:7 5018:7 5019:7 5030:7 5031:7 5041:7 5042:7 5053:7 5054:7 5064:7 5065:7 5076:7 5077:7 5088:7 5089:7 5099:7 5100:7 5111:7 5112:7 5122:7 5123:7 5134:7 5135:7 5145:7 5146:7 5157:7 5158:7 5169:7 5170:7 5180:7 5181:7 5192:7 5193:7 5203:7 5204:7 5215:7 5216:7 5226:7 5227:7 5238:7 5239:7 5250:7 5251:7 5261:7 5262:7 5273:7 5274:7 5284:7 5285:7 5296:7 5297:7 5307:7 5308:7; Transmission 1340:3 1340:3 3542:3 3542:3",
        },
    ),
    (
        "example-robot-data/robots/tiago_description/robots/tiago_no_hand.urdf",
        Opens {
            dof: 12,
            missing_meshes: 36,
            warnings: "InertiaDefect 177:5 177:5 206:5 206:5 1289:5 1364:5 1391:5; UnknownElement 818:7 858:7 1253:7 1261:7 1265:7 1269:7 1270:7 1274:7 1277:7 1278:7 1282:7 1318:7 1330:7 1342:7 1354:7; Transmission 1258:3 1258:3",
        },
    ),
    (
        "example-robot-data/robots/tiago_pro_description/robots/tiago_pro.urdf",
        Opens {
            dof: 33,
            missing_meshes: 85,
            warnings: "NoInertial 65:3 258:3 259:3 330:3 847:3 937:3 945:3 1039:3 1420:3 2007:3; UnknownAttribute 126:37 189:38; UnknownElement 448:5 449:5 477:5 537:5 538:5 566:5 626:5 627:5 655:5 715:5 716:5 744:5 2366:3 2431:3 2465:3; Mimic 1544:5 1606:5 1637:5 1668:5 1699:5 2131:5 2193:5 2224:5 2255:5 2286:5",
        },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur10_joint_limited_robot.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 322:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur10_robot.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 325:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur3.urdf",
        Refused {
            at: "6:1",
            says: "<robot>: the robot has no link; expected exactly one root link (a link that is no joint's child)",
        },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur3_gripper.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 352:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur3_joint_limited_robot.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 322:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur3_robot.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 323:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur5_gripper.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 372:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur5_joint_limited_robot.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 331:3" },
    ),
    (
        "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf",
        Opens { dof: 6, missing_meshes: 14, warnings: "NoInertial 331:3" },
    ),
    (
        "example-robot-data/robots/xarm_description/urdf/xarm7.urdf",
        Opens { dof: 7, missing_meshes: 16, warnings: "NoInertial 20:3 449:3; UnknownElement 26:3" },
    ),
    (
        "example-robot-data/robots/z1_description/urdf/z1.urdf",
        Opens { dof: 7, missing_meshes: 11, warnings: "NoInertial 28:3" },
    ),
    ("handwritten/colour_of_three_numbers.urdf", Opens { dof: 0, missing_meshes: 0, warnings: "Material 4:26 5:177" }),
    ("handwritten/floating_joint.urdf", Opens { dof: 6, missing_meshes: 0, warnings: "" }),
    ("handwritten/limit_without_effort.urdf", Opens { dof: 1, missing_meshes: 0, warnings: "NoLimitValue 6:98 6:98" }),
    (
        "handwritten/link_without_name.urdf",
        Refused { at: "5:3", says: "<link>: attribute `name` is missing; expected name=\"…\"" },
    ),
    ("handwritten/mirrored_mesh_scale.urdf", Opens { dof: 0, missing_meshes: 1, warnings: "" }),
    ("handwritten/multi_actuator_transmission.urdf", Opens { dof: 1, missing_meshes: 0, warnings: "Transmission 7:3" }),
    (
        "handwritten/nan_friction.urdf",
        Refused {
            at: "6:124",
            says: "<dynamics> in <joint name=\"elbow\">: attribute `friction` is \"nan\", not a finite number; expected a number",
        },
    ),
    (
        "handwritten/negative_damping.urdf",
        Refused {
            at: "6:110",
            says: "<dynamics> in <joint name=\"elbow\">: attribute `damping` is -0.5; expected a value ≥ 0 N m s/rad",
        },
    ),
    (
        "handwritten/non_positive_effort_and_velocity.urdf",
        Opens { dof: 1, missing_meshes: 0, warnings: "NoLimitValue 6:98 6:98" },
    ),
    ("handwritten/non_unit_axis.urdf", Opens { dof: 1, missing_meshes: 0, warnings: "AxisNormalised 6:81" }),
    (
        "handwritten/planar_joint.urdf",
        Refused {
            at: "6:3",
            says: "<joint name=\"slide\">: type `planar`: planar joints are not supported (urdfdom reads them; Lagrange's core has no planar joint: model it as two prismatic joints and a revolute one); expected revolute, continuous, prismatic, fixed or floating",
        },
    ),
    ("handwritten/revolute_without_limit.urdf", Opens { dof: 1, missing_meshes: 0, warnings: "MissingLimits 6:3" }),
    ("handwritten/texture_without_filename.urdf", Opens { dof: 0, missing_meshes: 0, warnings: "EmptyElement 4:26" }),
    (
        "handwritten/transmission_without_names.urdf",
        Opens { dof: 1, missing_meshes: 0, warnings: "Transmission 7:3 7:38" },
    ),
    ("handwritten/unnamed_robot.urdf", Opens { dof: 0, missing_meshes: 0, warnings: "UnnamedRobot 3:1" }),
    ("handwritten/urdf_version_2.urdf", Opens { dof: 0, missing_meshes: 0, warnings: "UrdfVersion 3:1" }),
    ("handwritten/zero_axis_fixed.urdf", Opens { dof: 0, missing_meshes: 0, warnings: "" }),
    (
        "handwritten/zero_axis_revolute.urdf",
        Refused {
            at: "6:79",
            says: "<axis> in <joint name=\"elbow\">: the axis \"0 0 0\" has zero length; expected a non-zero axis",
        },
    ),
    (
        "handwritten/zero_mesh_scale.urdf",
        Refused {
            at: "4:167",
            says: "<mesh> in <link name=\"base\">: attribute `scale` is \"1 0 1\"; expected three non-zero factors (a negative one mirrors the mesh)",
        },
    ),
    (
        "icub-models/robots/iCubGazeboV2_7/model.urdf",
        Opens {
            dof: 32,
            missing_meshes: 76,
            warnings: "NoInertial 24:3 91:3 126:3 163:3 170:3 177:3 184:3 221:3 228:3 235:3 242:3 249:3 256:3 263:3 270:3 277:3 284:3 291:3 298:3 305:3 312:3 319:3 326:3 333:3 340:3 347:3 354:3 361:3 368:3 375:3 382:3 389:3 396:3 403:3 410:3 417:3 424:3 431:3 438:3 445:3 452:3 459:3 466:3 473:3 480:3 487:3 554:3 589:3 596:3 603:3 610:3 617:3 624:3 631:3 638:3 645:3 652:3 659:3 666:3 673:3 680:3 687:3 694:3 701:3 708:3 715:3 722:3 729:3 736:3 743:3 750:3 757:3 764:3 771:3 868:3 875:3 882:3 889:3 986:3 993:3 1090:3 1097:3 1192:3 1199:3 1206:3 1213:3 1220:3 1227:3 1234:3 1241:3 1248:3 1255:3 1262:3 1269:3 1276:3 1283:3 1290:3 1297:3 1304:3 1311:3 1318:3 1325:3 1332:3 1339:3 1346:3 1353:3 1360:3 1427:3 1524:3 1531:3 1626:3 1633:3 1640:3 1647:3 1654:3 1661:3 1668:3 1675:3 1682:3 1689:3 1696:3 1703:3 1710:3 1717:3 1724:3 1731:3 1738:3 1745:3 1752:3 1759:3 1766:3 1773:3 1780:3 1787:3 1794:3 1861:3 1928:3 1963:3 2000:3 2007:3 2014:3 2021:3 2058:3 2125:3 2160:3 2167:3 2174:3 2181:3 2188:3 2195:3 2202:3 2209:3 2216:3 2223:3 2230:3 2237:3 2244:3 2251:3 2258:3 2265:3 2272:3 2279:3 2286:3 2293:3 2300:3 2307:3 2314:3 2321:3 2328:3 2335:3 2342:3 2349:3 2356:3 2363:3 2602:3",
        },
    ),
    (
        "icub-models/robots/iCubGenova03/model.urdf",
        Opens {
            dof: 32,
            missing_meshes: 56,
            warnings: "NoInertial 2:5 1290:5 1295:5 1300:5 1305:5; EmptyElement 15:17 52:17 82:17 119:17 149:17 186:17 216:17 239:17 269:17 292:17 315:17 352:17 382:17 412:17 435:17 458:17 495:17 525:17 562:17 592:17 615:17 645:17 668:17 691:17 728:17 758:17 788:17 818:17; InertiaDefect 41:9 41:9 94:9 447:9 470:9 581:9 604:9 604:9 634:9 634:9 747:9 747:9 777:9 807:9 830:9; MasslessMovingLink 393:5 400:5 423:5 769:5 806:5 829:5",
        },
    ),
    (
        "icub-models/robots/iCubGenova11/model.urdf",
        Opens {
            dof: 32,
            missing_meshes: 78,
            warnings: "NoInertial 24:3 91:3 126:3 163:3 170:3 177:3 184:3 221:3 228:3 235:3 242:3 249:3 256:3 263:3 270:3 277:3 284:3 291:3 298:3 305:3 312:3 319:3 326:3 333:3 340:3 347:3 354:3 361:3 368:3 375:3 382:3 389:3 396:3 403:3 410:3 417:3 424:3 431:3 438:3 445:3 452:3 459:3 466:3 473:3 480:3 487:3 554:3 589:3 596:3 603:3 610:3 617:3 624:3 631:3 638:3 645:3 652:3 659:3 666:3 673:3 680:3 687:3 694:3 701:3 708:3 715:3 722:3 729:3 736:3 743:3 750:3 757:3 764:3 771:3 868:3 875:3 882:3 889:3 986:3 993:3 1090:3 1097:3 1192:3 1199:3 1206:3 1213:3 1220:3 1227:3 1234:3 1241:3 1248:3 1255:3 1262:3 1269:3 1276:3 1283:3 1290:3 1297:3 1304:3 1311:3 1318:3 1325:3 1332:3 1339:3 1346:3 1353:3 1360:3 1427:3 1524:3 1531:3 1626:3 1633:3 1640:3 1647:3 1654:3 1661:3 1668:3 1675:3 1682:3 1689:3 1696:3 1703:3 1710:3 1717:3 1724:3 1731:3 1738:3 1745:3 1752:3 1759:3 1766:3 1773:3 1780:3 1787:3 1794:3 1861:3 1928:3 1963:3 2000:3 2007:3 2014:3 2021:3 2058:3 2125:3 2160:3 2167:3 2174:3 2181:3 2188:3 2195:3 2202:3 2209:3 2216:3 2223:3 2230:3 2237:3 2244:3 2251:3 2258:3 2265:3 2272:3 2279:3 2286:3 2293:3 2300:3 2307:3 2314:3 2321:3 2328:3 2335:3 2342:3 2349:3 2356:3 2363:3 2602:3",
        },
    ),
    ("icub-models/robots/left_hand_mk3/model.urdf", Opens { dof: 11, missing_meshes: 24, warnings: "" }),
    ("icub-models/robots/left_wrist_mk2/model.urdf", Opens { dof: 3, missing_meshes: 8, warnings: "" }),
];

/// `manifest.tsv`: each file → (its degrees of freedom, its meshes), as `tools/collect.py`
/// counted them from the XML.
fn manifest_counts() -> BTreeMap<String, (usize, usize)> {
    let text = std::fs::read_to_string(corpus().join("manifest.tsv")).expect("manifest.tsv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split('\t').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).expect("a manifest column");
    let (file, moving, meshes) = (column("file"), column("dof"), column("meshes"));
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split('\t').collect();
            let number = |i: usize| cells[i].parse::<usize>().expect("a count");
            (cells[file].to_string(), (number(moving), number(meshes)))
        })
        .collect()
}

/// The `.urdf` files below `dir`, relative to the corpus, sorted.
fn urdf_files(dir: &Path, out: &mut BTreeSet<String>) {
    for entry in std::fs::read_dir(dir).expect("the corpus folder") {
        let path = entry.expect("a folder entry").path();
        if path.is_dir() {
            urdf_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "urdf") {
            let relative = path.strip_prefix(corpus()).expect("inside the corpus");
            out.insert(relative.to_string_lossy().replace('\\', "/"));
        }
    }
}

/// `line:column` of a location.
fn at(line: u32, column: u32) -> String {
    format!("{line}:{column}")
}

/// The warnings other than missing meshes, as [`Outcome::Opens`] lists them.
fn warnings_text(robot: &Robot) -> String {
    let mut kinds: Vec<(WarningKind, Vec<String>)> = Vec::new();
    for w in robot.report.warnings.iter().filter(|w| w.kind != MissingMesh) {
        let place = w.location.as_ref().map_or("?".to_string(), |l| at(l.line, l.column));
        match kinds.iter_mut().find(|(k, _)| *k == w.kind) {
            Some((_, places)) => places.push(place),
            None => kinds.push((w.kind, vec![place])),
        }
    }
    let groups: Vec<String> = kinds.iter().map(|(k, places)| format!("{k:?} {}", places.join(" "))).collect();
    groups.join("; ")
}

/// The `line:column` of an error and its message after `file:line:column: `.
fn error_text(e: &ImportError) -> (String, String) {
    let message = e.to_string();
    match e.location() {
        Some(l) => (at(l.line, l.column), message.strip_prefix(&format!("{l}: ")).unwrap_or(&message).to_string()),
        None => ("?".to_string(), message),
    }
}

/// The table row (in the table's syntax) of an import.
fn row(file: &str, result: &Result<Robot, ImportError>) -> String {
    match result {
        Ok(robot) => format!(
            "(\"{file}\", Opens {{ dof: {}, missing_meshes: {}, warnings: \"{}\" }}),",
            robot.model.nv(),
            robot.report.of_kind(MissingMesh).count(),
            warnings_text(robot)
        ),
        Err(e) => {
            let (place, says) = error_text(e);
            format!("(\"{file}\", Refused {{ at: \"{place}\", says: {says:?} }}),")
        }
    }
}

/// Whether `result` is what `expected` says; `Err` says how it differs.
fn check(result: &Result<Robot, ImportError>, expected: &Outcome) -> Result<(), String> {
    match (result, expected) {
        (Ok(robot), Opens { dof, missing_meshes, warnings }) => {
            if robot.model.nv() != *dof {
                return Err(format!("{} degrees of freedom, expected {dof}", robot.model.nv()));
            }
            let got = warnings_text(robot);
            if got != *warnings {
                return Err(format!("warnings \"{got}\", expected \"{warnings}\""));
            }
            check_missing_meshes(robot, *missing_meshes)
        }
        (Err(e), Refused { at: location, says }) => {
            let (place, message) = error_text(e);
            if place != *location || message != *says {
                return Err(format!("refused at {place} with `{message}`, expected {location} with `{says}`"));
            }
            Ok(())
        }
        (Ok(_), Refused { .. }) => Err("opens, expected a refusal".to_string()),
        (Err(e), Opens { .. }) => Err(format!("refused: {e}")),
    }
}

/// One located warning per mesh that was not found, and `expected` of them.
fn check_missing_meshes(robot: &Robot, expected: usize) -> Result<(), String> {
    let unresolved = robot
        .visuals
        .iter()
        .chain(&robot.collisions)
        .filter(|s| matches!(s.geometry, Geometry::Mesh { resolved: None, .. }))
        .count();
    let warnings: Vec<_> = robot.report.of_kind(MissingMesh).collect();
    let places: BTreeSet<_> = warnings.iter().map(|w| w.location.as_ref().map(|l| (l.line, l.column))).collect();
    if warnings.len() != expected || unresolved != expected || places.len() != expected || places.contains(&None) {
        return Err(format!(
            "{} missing-mesh warnings at {} places for {unresolved} unresolved meshes, expected {expected}",
            warnings.len(),
            places.len()
        ));
    }
    Ok(())
}

#[test]
#[allow(clippy::result_large_err)] // the crate's error type, as returned by the readers
fn the_table_covers_every_corpus_file_and_each_import_gives_its_row() {
    let mut files = BTreeSet::new();
    urdf_files(&corpus(), &mut files);
    let listed: BTreeSet<String> = TABLE.iter().map(|(f, _)| f.to_string()).collect();
    let mut problems: Vec<String> = Vec::new();
    for file in files.difference(&listed) {
        let result = load(&corpus().join(file), &UrdfOptions::default());
        problems.push(format!("no row for {file}; the import gives\n    {}", row(file, &result)));
    }
    for file in listed.difference(&files) {
        problems.push(format!("a row for {file}, which is not in the corpus"));
    }
    assert_eq!(listed.len(), TABLE.len(), "a file has two rows");
    // The manifest lists every file; what opens has the moving joints and the meshes
    // the XML has (each mesh missing: the corpus keeps no mesh).
    let counts = manifest_counts();
    assert_eq!(
        counts.keys().cloned().collect::<BTreeSet<_>>(),
        files,
        "manifest.tsv is out of date: run tools/collect.py"
    );
    for (file, expected) in TABLE {
        if let (Opens { dof, missing_meshes, .. }, Some(&(moving, meshes))) = (expected, counts.get(*file))
            && (*dof, *missing_meshes) != (moving, meshes)
        {
            problems.push(format!(
                "{file}: the row says {dof} dof and {missing_meshes} missing meshes; the XML has {moving} degrees of freedom and {meshes} meshes"
            ));
        }
    }
    for (file, expected) in TABLE.iter().filter(|(f, _)| files.contains(*f)) {
        let result = catch_unwind(|| load(&corpus().join(file), &UrdfOptions::default()));
        let Ok(result) = result else {
            problems.push(format!("{file}: the import panicked"));
            continue;
        };
        if let Err(why) = check(&result, expected) {
            problems.push(format!("{file}: {why}; the import gives\n    {}", row(file, &result)));
        }
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
    assert!(files.len() >= 30, "only {} corpus files", files.len());
}

/// The initial pose: neutral (0, identity rotations), or the middle of the limits
/// where 0 is outside them.
fn initial_pose(model: &Model) -> DVector<f64> {
    let mut q = lagrange::configuration::neutral(model);
    for (k, joint) in model.joints().iter().enumerate() {
        if let Some(l) = joint.limits.filter(|l| l.enforced && !(l.lower..=l.upper).contains(&0.0)) {
            q[model.idx_q(k)] = 0.5 * (l.lower + l.upper);
        }
    }
    q
}

/// PD gains for a 10 rad/s response of each joint with the others held: kp = m ω²,
/// kd = 2 m ω with m the joint's diagonal entry of the mass matrix at `q`.
fn pd_gains(model: &Model, q: &DVector<f64>) -> Vec<Gains> {
    let mut data = Data::new(model);
    let mass = crba(model, &mut data, q);
    let omega: f64 = 10.0;
    (0..model.nv()).map(|k| Gains { kp: mass[(k, k)] * omega * omega, kd: 2.0 * mass[(k, k)] * omega }).collect()
}

/// Runs 1000 steps of 1 ms under zero torque, then 1000 holding the initial pose with
/// the PD controller. `Err` is the first simulator error (a non-finite state).
fn simulate(model: &Model) -> Result<(), String> {
    let q0 = initial_pose(model);
    let gains = pd_gains(model, &q0);
    let mut sim = Simulator::new(model.clone(), Integrator::SemiImplicitEuler, 1e-3).map_err(|e| e.to_string())?;
    let at_rest = || SimState::new(q0.clone(), DVector::zeros(model.nv()));
    let mut state = at_rest();
    for _ in 0..1000 {
        sim.step(&mut state).map_err(|e| format!("zero torque: {e}"))?;
    }
    sim.set_controller(Controller::Pd, &gains).map_err(|e| e.to_string())?;
    // Targets on the joints with one degree of freedom; a free-flyer takes no torque.
    let targets: Vec<Command> = (0..model.nv())
        .map(|k| match model.scalar_q_index(k) {
            Some(i) => Command::Position { q: q0[i], qd: 0.0 },
            None => Command::Torque(0.0),
        })
        .collect();
    sim.set_commands(&targets).map_err(|e| e.to_string())?;
    let mut state = at_rest();
    for _ in 0..1000 {
        sim.step(&mut state).map_err(|e| format!("PD: {e}"))?;
    }
    Ok(())
}

/// The corpus robots whose simulation stops with a clean error (a non-finite state),
/// and why; each must be physically invalid. Every other robot that opens stays finite.
const DIVERGES: &[(&str, &str)] = &[
    (
        "example-robot-data/robots/romeo_description/urdf/romeo.urdf",
        "24 massless moving bodies (the finger links, mass 0): a singular mass matrix",
    ),
    (
        "example-robot-data/robots/romeo_description/urdf/romeo_laas_small.urdf",
        "2 massless moving bodies (the grippers, no <inertial>): a singular mass matrix",
    ),
];

#[test]
fn no_corpus_robot_panics_in_the_simulator_and_valid_ones_stay_finite() {
    let mut files = BTreeSet::new();
    urdf_files(&corpus(), &mut files);
    let mut problems = Vec::new();
    let mut simulated = 0;
    for file in &files {
        let Ok(robot) = load(&corpus().join(file), &UrdfOptions::default()) else { continue };
        let valid = robot.report.of_kind(WarningKind::MasslessMovingLink).count() == 0
            && robot.report.of_kind(WarningKind::InertiaDefect).count() == 0;
        let diverges = DIVERGES.iter().any(|(f, _)| f == file);
        match catch_unwind(AssertUnwindSafe(|| simulate(&robot.model))) {
            Err(_) => problems.push(format!("{file}: the simulator panicked (nv = {})", robot.model.nv())),
            Ok(Err(e)) if valid => problems.push(format!("{file}: a valid model diverged: {e}")),
            Ok(Err(e)) if !diverges => problems.push(format!("{file}: diverged, not listed in DIVERGES: {e}")),
            Ok(Ok(())) if diverges => problems.push(format!("{file}: listed in DIVERGES but stays finite")),
            Ok(_) => {}
        }
        simulated += 1;
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
    assert!(simulated >= 30, "only {simulated} corpus robots simulated");
}
