g 20; r; g 50; r; g 100; r; g 200; r; g 400; hessian; hessian; printf "AREA4 %20.15f\n", total_area; r; g 400; hessian; hessian; printf "AREA5 %20.15f\n", total_area; r; g 200; hessian; hessian; hessian; printf "AREA6 %20.15f\n", total_area;
q
